# skeleton_headless: an OSMesa (llvmpipe) GL context and the one function that
# renders a model to an Image with it. Needs no display.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(skeleton_headless STATIC OsmesaContext.cpp OffscreenRender.cpp)
target_include_directories(skeleton_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_headless PUBLIC skeleton::render skeleton_image PRIVATE PkgConfig::OSMESA)
skeleton_warnings(skeleton_headless)
