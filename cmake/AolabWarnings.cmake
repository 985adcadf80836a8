# aolab_warnings(TARGET): the project's warnings, errors with AOLAB_WARNINGS_AS_ERRORS (on in CI).
option(AOLAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)

function(aolab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string operator+ (GCC bug 105651):
  # a false positive about code no project writes, so it stays off for that compiler.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(AOLAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
