# Kernel tests. Those that load plugins depend on vermeer_plugins so the
# plugin folder (VERMEER_PLUGIN_BUILD_DIR) is up to date when they run.
set(VERMEER_KERNEL_TESTS
  film_test
  image_output_test
  sampler_test
  spawn_test
  primitive_test
  shapes_test
  csg_test
  mesh_test
  mesh_file_test
  camera_test
  camera_projection_test
  effect_plan_test
  render_test
  determinism_test
  render_checkpoint_test
  reflectance_test
  appearance_test
  pattern_test
  noise_test
  focal_blur_test
  pixel_sampling_test
  text_test
  isosurface_test
  normal_test
  prism_test
  poly_test
  blob_test
  revolution_test
  polygon_test
  bicubic_patch_test
  cell_pattern_test
  image_map_test
  warp_test
  motion_blur_test
  glossy_test
  realistic_camera_test
  julia_fractal_test
  height_field_test
  sphere_sweep_test
  ovus_test
  parametric_test
  grazing_test)
set(VERMEER_KERNEL_TESTS_WITH_PLUGINS primitive_test shapes_test csg_test mesh_test mesh_file_test camera_test
    camera_projection_test effect_plan_test render_test determinism_test render_checkpoint_test appearance_test pattern_test noise_test
    focal_blur_test pixel_sampling_test text_test isosurface_test prism_test poly_test blob_test revolution_test polygon_test
    bicubic_patch_test motion_blur_test glossy_test realistic_camera_test julia_fractal_test height_field_test sphere_sweep_test ovus_test
    parametric_test grazing_test)
# The accuracy work's (issue #9): exact ray counts by kind.
list(APPEND VERMEER_KERNEL_TESTS ray_count_test)
list(APPEND VERMEER_KERNEL_TESTS_WITH_PLUGINS ray_count_test)
# Dispersion's spectral bands and hues (issue #6).
list(APPEND VERMEER_KERNEL_TESTS spectral_test)

foreach(test IN LISTS VERMEER_KERNEL_TESTS)
  vermeer_add_test(${test} SOURCES ${test}.cpp LIBS vermeer::kernel)
  # Internal kernel headers (sampler.hpp, spawn.hpp, ...) are tested directly.
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../kernel/src" "${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
foreach(test IN LISTS VERMEER_KERNEL_TESTS_WITH_PLUGINS)
  add_dependencies(${test} vermeer_plugins)
endforeach()
target_link_libraries(image_output_test PRIVATE OpenImageIO::OpenImageIO)
target_link_libraries(mesh_file_test PRIVATE OpenMeshCore)
# Palette PNGs are written with libpng (OpenImageIO writes no palettes).
find_package(PNG REQUIRED)
target_link_libraries(height_field_test PRIVATE PNG::PNG)
# The realistic camera's lens tracer is header-only beside its plugin; the
# test reads the double Gauss of the examples.
target_include_directories(realistic_camera_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/camera")
target_compile_definitions(realistic_camera_test PRIVATE VERMEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Every primitive plugin on the same questions (issue #5's "Done when").
vermeer_add_test(primitive_conformance_test SOURCES primitive_conformance_test.cpp LIBS vermeer::kernel)
target_include_directories(primitive_conformance_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(primitive_conformance_test vermeer_plugins)
