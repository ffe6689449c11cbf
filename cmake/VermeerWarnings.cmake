# Warnings on for our own targets only; dependencies' headers are system headers.
function(vermeer_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
endfunction()
