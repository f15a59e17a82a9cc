# Warnings for the project's own targets (never for vendored or system headers).
add_library(dancepro_warnings INTERFACE)
target_compile_options(dancepro_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${DANCEPRO_WERROR}>>:-Werror>)
