# skeleton_video: RGBA frames to an H.264 .mp4 or .mkv with FFmpeg's libraries
# (Debian's libavformat-dev, libavcodec-dev, libswscale-dev, libavutil-dev),
# and their sound as AAC, resampled with libswresample-dev.
# No GL and nothing of the scene: the core's Diagnostic and OutputFile only.
find_package(PkgConfig REQUIRED)
# GLOBAL: the tests read the videos back with the same libraries.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil
                  libswresample)
add_library(skeleton_video STATIC VideoWriter.cpp AudioTrack.cpp)
target_include_directories(skeleton_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_video PUBLIC skeleton::core PRIVATE PkgConfig::LIBAV)
skeleton_warnings(skeleton_video)
