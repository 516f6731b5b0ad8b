# skeleton_image: RGBA images and PNG files (stb from Debian's libstb-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(skeleton_image STATIC Image.cpp)
target_include_directories(skeleton_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_image PUBLIC skeleton::core PRIVATE PkgConfig::STB)
skeleton_warnings(skeleton_image)
