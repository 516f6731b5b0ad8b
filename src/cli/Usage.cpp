#include "cli/Usage.h"

#include <algorithm>
#include <iostream>
#include <vector>

#include "skeleton/formats/Diagnostic.h"

namespace skel::cli {

namespace {

// "check, dump, render, convert or mirror": every command `app` declares.
std::string commandList(const CLI::App& app) {
    const std::vector<const CLI::App*> commands =
        app.get_subcommands([](const CLI::App*) { return true; });
    std::string list;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        list += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i]->get_name();
    }
    return list;
}

// How the option is written on the command line: "--output", "FILE".
std::string optionName(const CLI::Option& option) {
    if (!option.get_lnames().empty()) {
        return "--" + option.get_lnames().front();
    }
    if (!option.get_snames().empty()) {
        return "-" + option.get_snames().front();
    }
    return option.get_name(true);
}

const CLI::App* enteredCommand(const CLI::App& app) {
    const std::vector<CLI::App*> entered = app.get_subcommands();
    return entered.empty() ? nullptr : entered.front();
}

// The words `app` did not take, in the order given, without the "--" that
// ended its options (remaining_size does not count it).
std::vector<std::string> leftOver(const CLI::App& app) {
    std::vector<std::string> words = app.remaining();
    if (app.remaining_size() < words.size()) {
        for (auto w = words.begin(); w != words.end(); ++w) {
            if (*w == "--") {
                words.erase(w);
                break;
            }
        }
    }
    return words;
}

// ExtrasError: the words no option or positional took, the program's
// first, then the command's.
std::string unexpected(const CLI::App& app) {
    std::vector<std::string> words = leftOver(app);
    if (const CLI::App* command = enteredCommand(app)) {
        const std::vector<std::string> more = leftOver(*command);
        words.insert(words.end(), more.begin(), more.end());
    }
    std::string list;
    for (const std::string& word : words) {
        list += (list.empty() ? "" : " ") + word;
    }
    return std::string("unexpected argument") + (words.size() == 1 ? "" : "s") + " '" + list + "'";
}

// RequiredError: no command, or a required option of the command missing
// (after the words no option took, which CLI11 finds later, and saying which
// option took the missing one's name as its value).
std::string missing(const CLI::App& app, int argc, const char* const* argv) {
    const CLI::App* command = enteredCommand(app);
    if (command && (!leftOver(app).empty() || !leftOver(*command).empty())) {
        return unexpected(app);
    }
    if (command == nullptr) {
        if (argc > 1 && argv[1][0] != '-') {
            return std::string("unknown command '") + argv[1] + "': expected " + commandList(app);
        }
        return "a command is required: " + commandList(app);
    }
    for (const CLI::Option* option : command->get_options()) {
        if (!option->get_required() || option->count() != 0) {
            continue;
        }
        std::vector<std::string> names;
        for (const std::string& n : option->get_snames()) {
            names.push_back("-" + n);
        }
        for (const std::string& n : option->get_lnames()) {
            names.push_back("--" + n);
        }
        for (const CLI::Option* taker : command->get_options()) {
            for (const std::string& value : taker->results()) {
                if (std::find(names.begin(), names.end(), value) != names.end()) {
                    return optionName(*option) + " is required: '" + value +
                           "' was read as a value of " + optionName(*taker) + " (give " + value +
                           " before " + optionName(*taker) + ")";
                }
            }
        }
        return optionName(*option) + " is required";
    }
    return "a required argument is missing";
}

// ArgumentMismatch: an option with no value, or given more than once. CLI11
// takes the word after an option as its value whatever it looks like, so a
// value is missing only when the words run out: the option is the last word.
std::string mismatch(const CLI::App& app, int argc, const char* const* argv) {
    const CLI::App* command = enteredCommand(app);
    if (command == nullptr) {
        return "an option's values do not match it";
    }
    const std::string last = argc > 1 ? argv[argc - 1] : "";
    const CLI::Option* option = last.rfind('-', 0) == 0
                                    ? command->get_option_no_throw(last.substr(0, last.find('=')))
                                    : nullptr;
    if (option != nullptr && !option->get_positional()) {
        return optionName(*option) + " needs a value";
    }
    for (const CLI::Option* o : command->get_options()) {
        if (o->count() > 1) {
            return optionName(*o) + " is given " + counted(o->count(), "time") + ": give it once";
        }
    }
    return "an option's values do not match it";
}

// What an option of CLI11's type name `type` takes ("INT:NONNEGATIVE": "a
// whole number >= 0"): its type, then its check.
std::string takes(const std::string& type) {
    const std::size_t colon = type.find(':');
    const std::string base = type.substr(0, colon);
    std::string check = colon == std::string::npos ? "" : type.substr(colon + 1);
    const std::string kind = base == "INT"     ? "a whole number"
                             : base == "UINT"  ? "a whole number >= 0"
                             : base == "FLOAT" ? "a number"
                                               : "a value";
    if (check == "NONNEGATIVE") {
        check = ">= 0";
    } else if (check.rfind(base + " in ", 0) == 0) {
        check = check.substr(base.size() + 1);  // "FLOAT in [1 - 240]": "in [1 - 240]".
    }
    return kind + (check.empty() ? "" : " " + check);
}

// ConversionError ("Could not convert: --skin = x") and ValidationError
// ("--skin: Value x not in range ..."): CLI11 names the option first.
std::string badValue(const CLI::ParseError& error, const CLI::App& app, int argc,
                     const char* const* argv) {
    const CLI::App* command = enteredCommand(app);
    const std::string what = error.what();
    const CLI::Option* named = nullptr;
    std::size_t longest = 0;
    for (const CLI::Option* o : (command ? command : &app)->get_options()) {
        const std::string name = optionName(*o);
        const std::size_t at = what.find(name);
        const char after = at == std::string::npos || at + name.size() >= what.size()
                               ? '\0'
                               : what[at + name.size()];
        if (at != std::string::npos && (after == ':' || after == ' ') && name.size() > longest) {
            named = o;
            longest = name.size();
        }
    }
    if (named == nullptr) {
        return "an option's value is not one it takes";
    }
    const std::string name = optionName(*named);
    std::string value;
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word == name && i + 1 < argc) {
            value = argv[i + 1];
        } else if (word.rfind(name + "=", 0) == 0) {
            value = word.substr(name.size() + 1);
        }
    }
    return name + " does not take '" + value + "': it takes " + takes(named->get_type_name());
}

}  // namespace

int usageError(const std::string& what, const std::string& command) {
    std::cerr << "skeleton-cli: error: " << what << " (see 'skeleton-cli "
              << (command.empty() ? "" : command + " ") << "--help')\n";
    return kExitUsage;
}

std::string commandName(const CLI::App& app) {
    const CLI::App* command = enteredCommand(app);
    return command ? command->get_name() : "";
}

std::string usageMessage(const CLI::ParseError& error, const CLI::App& app, int argc,
                         const char* const* argv) {
    if (dynamic_cast<const CLI::RequiredError*>(&error)) {
        return missing(app, argc, argv);
    }
    if (dynamic_cast<const CLI::ExtrasError*>(&error)) {
        return unexpected(app);
    }
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
        return mismatch(app, argc, argv);
    }
    if (dynamic_cast<const CLI::ConversionError*>(&error) ||
        dynamic_cast<const CLI::ValidationError*>(&error)) {
        return badValue(error, app, argc, argv);
    }
    if (dynamic_cast<const CLI::RequiresError*>(&error)) {
        return "an option is given without the one it needs";
    }
    if (dynamic_cast<const CLI::ExcludesError*>(&error)) {
        return "options are given together that exclude each other";
    }
    return "the command line cannot be read";
}

}  // namespace skel::cli
