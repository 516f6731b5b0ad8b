# skeleton_warnings(target): the project's warning flags, errors with SKELETON_WERROR.
function(skeleton_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)
    if(SKELETON_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
