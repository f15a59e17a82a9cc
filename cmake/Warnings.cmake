# Warnings for the project's own targets (never for vendored or system headers).
add_library(dancepro_warnings INTERFACE)
target_compile_options(dancepro_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${DANCEPRO_WERROR}>>:-Werror>)
# GCC 12 at -O3 reports false -Wrestrict, -Wstringop-overflow and -Warray-bounds inside
# std::string's operator+ (GCC bugs 105651, 105329 and 107852, fixed in 13); Debian 12's compiler
# is 12.2, so these three checks are off there rather than worked around in every caller.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dancepro_warnings INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds>)
endif()
