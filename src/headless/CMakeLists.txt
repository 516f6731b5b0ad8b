# skeleton_headless: an OSMesa (llvmpipe) GL context and the one function that
# renders a model to an Image with it. Needs no display.
#
# libOSMesa is opened with dlopen when the first context is made, not linked:
# it brings libLLVM, whose loading is ~60 ms of every run of a program linked
# to it, and `skeleton-cli check` and `dump` never draw. Only its header is
# needed at build time; the name to open is the library's soname, which
# Debian's development symlink (libOSMesa.so -> libOSMesa.so.8) names.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
find_library(OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(READ_SYMLINK ${OSMESA_LIBRARY} osmesa_soname)
if(NOT osmesa_soname)
    set(osmesa_soname ${OSMESA_LIBRARY})  # Not a symlink: open the file itself.
endif()
get_filename_component(osmesa_soname ${osmesa_soname} NAME)
message(STATUS "OSMesa: ${OSMESA_LIBRARY}, opened at run time as ${osmesa_soname}")

add_library(skeleton_headless STATIC OsmesaContext.cpp OffscreenRender.cpp)
target_include_directories(skeleton_headless PUBLIC ${PROJECT_SOURCE_DIR}/src
                                             PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(skeleton_headless PRIVATE SKELETON_OSMESA_SONAME="${osmesa_soname}")
target_link_libraries(skeleton_headless PUBLIC skeleton::render skeleton_image PRIVATE ${CMAKE_DL_LIBS})
skeleton_warnings(skeleton_headless)
