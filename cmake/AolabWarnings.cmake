# aolab_warnings(TARGET): the project's warnings, errors with AOLAB_WARNINGS_AS_ERRORS (on in CI).
option(AOLAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)

function(aolab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(AOLAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
