# Warnings and sanitizers for gspm's own targets only (never for dependencies).
add_library(gspm_options INTERFACE)
target_compile_options(gspm_options INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wno-missing-field-initializers)
if(GSPM_SANITIZE)
  target_compile_options(gspm_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(gspm_options INTERFACE -fsanitize=address,undefined)
endif()
# Release keeps assertions for GSPM_CHECK but drops debug-only GSPM_DCHECK.
target_compile_definitions(gspm_options INTERFACE $<$<CONFIG:Debug>:GSPM_DEBUG_CHECKS=1>)
