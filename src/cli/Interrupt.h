// InterruptGuard: while one lives, SIGINT and SIGTERM only set a flag, so a
// writer that polls signal() between frames can remove its temporary file
// before the process ends; endAsSignalled() then ends it as the signal would
// have (the shell sees 130 or 143).
#pragma once

namespace skel::cli {

class InterruptGuard {
  public:
    InterruptGuard();   // Installs the handlers (SA_RESTART: calls go on).
    ~InterruptGuard();  // Puts the old ones back.
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // 0, or the first signal received since construction.
    int signal() const;

    // Restores the default action of signal() and raises it again.
    [[noreturn]] void endAsSignalled() const;
};

}  // namespace skel::cli
