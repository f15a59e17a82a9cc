# Warnings for the project's own targets (never for vendored or system headers).
add_library(dancepro_warnings INTERFACE)
target_compile_options(dancepro_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${DANCEPRO_WERROR}>>:-Werror>)
# GCC 12 at -O3 reports a false -Wrestrict and -Wstringop-overflow inside std::string's
# operator+ (GCC bugs 105651 and 105329, fixed in 13); Debian 12's compiler is 12.2, so these two
# checks are off there rather than worked around in every caller.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dancepro_warnings INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict -Wno-stringop-overflow>)
endif()
