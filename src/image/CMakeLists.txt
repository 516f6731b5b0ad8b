# skeleton_image: RGBA images and PNG files (stb from Debian's libstb-dev;
# its PNG writer deflates with zlib, from zlib1g-dev); FrameWriter, the thread
# a sequence of them is written or encoded on (the CLI's and the window's).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
add_library(skeleton_image STATIC Image.cpp FrameWriter.cpp)
target_include_directories(skeleton_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_image PUBLIC skeleton::core Threads::Threads PRIVATE PkgConfig::STB ZLIB::ZLIB)
skeleton_warnings(skeleton_image)
