# VERMEER_SANITIZE=ON builds everything (kernel, lang, plugins, modules,
# tests) with AddressSanitizer and UndefinedBehaviorSanitizer, for CI's
# sanitizer job (`./quickstart.sh sanitize`, a build directory of its own).
# Undefined behaviour stops the program (-fno-sanitize-recover) so a test
# fails instead of printing a warning nobody reads. Debian's libraries
# (Embree, TBB, OpenImageIO, Open MPI) are not instrumented; their leaks
# are not ours to report (tests/lsan-suppressions.txt).
option(VERMEER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VERMEER_SANITIZE)
  set(vermeer_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # (GCC warns -Wmaybe-uninitialized inside OpenMesh's vectors with these
  # flags only: a false positive its manual warns of, left visible.)
  add_compile_options(${vermeer_sanitize_flags})
  add_link_options(${vermeer_sanitize_flags})
endif()
