find_package(GTest REQUIRED)
include(GoogleTest)

add_library(depict_test_helpers STATIC helpers.cpp)
target_link_libraries(depict_test_helpers PUBLIC depict GTest::gtest)
target_compile_definitions(depict_test_helpers PRIVATE
  DEPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEPICT_CLI_PATH="$<TARGET_FILE:depict_cli>")
target_include_directories(depict_test_helpers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Three runners, one per CTest label: unit tests (no label), tests that need an OpenGL context
# (label gl, run on llvmpipe in CI), tests on real inputs from scripts/test-data.sh (label data).
function(depict_test_runner name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE depict_test_helpers depict_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DEPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEPICT_CLI_PATH="$<TARGET_FILE:depict_cli>")
  add_dependencies(${name} depict_cli)
  if(DEPICT_HAVE_STUDIO)
    target_compile_definitions(${name} PRIVATE DEPICT_HAVE_STUDIO=1)
  endif()
  if(label)
    gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

depict_test_runner(depict_tests ""
  core/file_test.cpp
  core/rng_test.cpp
  core/progress_test.cpp
  core/parallel_test.cpp
  core/background_test.cpp
  core/memory_test.cpp
  color/spaces_test.cpp
  color/difference_test.cpp
  color/terms_test.cpp
  image/io_test.cpp
  image/filter_test.cpp
  image/draw_test.cpp
  image/exr_test.cpp
  mesh/mesh_test.cpp
  mesh/procedural_test.cpp
  mesh/abstract_shapes_test.cpp
  mesh/curvature_test.cpp
  mesh/io_test.cpp
  scene/camera_test.cpp
  scene/camera_path_test.cpp
  scene/animation_test.cpp
  scene/deform_test.cpp
  scene/object_motion_test.cpp
  scene/style_test.cpp
  scene/style_schema_test.cpp
  scene/scene_document_test.cpp
  render/toon_texture_test.cpp
  render/lines_test.cpp
  render/pattern_frame_test.cpp
  gl/shader_source_test.cpp
  geom/polyline_test.cpp
  geom/hausdorff_test.cpp
  drawing/drawing_test.cpp
  drawing/svg_test.cpp
  simplify/simplify_test.cpp
  mesh/particles_test.cpp
  palette/palette_test.cpp
  palette/recolor_test.cpp
  geom/pattern_geom_test.cpp
  synth/synth_test.cpp
  cli/color_cli_test.cpp
  cli/draw_cli_test.cpp
  cli/palette_cli_test.cpp
  cli/synth_cli_test.cpp
)
depict_test_runner(depict_gl_tests "gl"
  gl/context_test.cpp
  gl/framebuffer_test.cpp
  render/toon_test.cpp
  render/material_test.cpp
  render/orthographic_test.cpp
  render/xtoon_test.cpp
  render/pattern_render_test.cpp
  render/painterly_test.cpp
  render/sequence_test.cpp
  render/passes_test.cpp
  render/timing_test.cpp
  render/scene_renderer_test.cpp
  cli/scene_cli_test.cpp
  cli/render_cli_test.cpp
  cli/render_outputs_test.cpp
  cli/threads_test.cpp
  cli/torture_test.cpp
  cli/demo_cli_test.cpp
  cli/studio_test.cpp
)
depict_test_runner(depict_data_tests "data"
  color/ciede2000_data_test.cpp
  image/io_data_test.cpp
  mesh/io_data_test.cpp
  drawing/hershey_data_test.cpp
  drawing/svg_data_test.cpp
  color/terms_data_test.cpp
  palette/palette_data_test.cpp
  synth/synth_data_test.cpp
)

# The fuzz targets' seeds and kept regression inputs (tests/fuzz_corpus/<target>/regress_*),
# replayed through the same harnesses without libFuzzer: each must end without a crash, an
# uncaught exception or a hang (the time limit).
foreach(name image style scene positions_cells scap svg simplify palette synth mesh motion)
  add_executable(replay_${name} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp
                                ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE depict depict_warnings)
  add_test(NAME FuzzReplay.${name}
    COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus/${name})
  set_tests_properties(FuzzReplay.${name} PROPERTIES TIMEOUT 120)
endforeach()

# The viewer validates its inputs before it opens a window: no display needed for bad input.
if(TARGET depict_view)
  add_test(NAME Viewer.BadInputExitsWith2
    COMMAND sh -c "$<TARGET_FILE:depict_view> /no/such/mesh.obj 2> err.txt; rc=$?; test $rc -eq 2 && grep -q 'no such file' err.txt"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# The viewer opens a real window: run it under a virtual X server when there is one. Its
# screenshot is the same engine's picture: byte for byte what `depict render` writes for the
# same mesh, style and size.
find_program(XVFB_RUN xvfb-run)
if(TARGET depict_view AND XVFB_RUN)
  add_test(NAME Viewer.ScreenshotUnderXvfb
    COMMAND sh -c "rm -f view_test.png view_render.png && ${XVFB_RUN} -a -s '-screen 0 640x480x24' $<TARGET_FILE:depict_view> builtin:torus --size 64x48 --style warm --screenshot view_test.png && $<TARGET_FILE:depict_cli> render builtin:torus --size 64x48 --style warm -o view_render.png -q && cmp view_test.png view_render.png"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Viewer.ScreenshotUnderXvfb PROPERTIES LABELS gl TIMEOUT 120)
endif()

# The Python package (tests/python, pytest): each file one CTest test, run with the interpreter
# the package was built for, importing it from the build tree; DEPICT_CLI is the built depict
# the tests compare with. Label python; the render tests need GL too.
if(DEPICT_HAVE_PYTHON)
  foreach(name color image styles render deform drawing palette docs dask)
    add_test(NAME Python.${name}
      COMMAND ${DEPICT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(Python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DEPICT_CLI=$<TARGET_FILE:depict_cli>;PYTHONDONTWRITEBYTECODE=1"
      LABELS python TIMEOUT 600)
  endforeach()
  set_tests_properties(Python.render Python.deform Python.docs Python.dask PROPERTIES LABELS "python;gl")
  # The Blender add-on (blender/depict_addon) in Blender itself: skipped without Blender.
  add_test(NAME Blender.Addon
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/run.sh ${CMAKE_BINARY_DIR}/python
            $<TARGET_FILE:depict_cli> ${CMAKE_CURRENT_BINARY_DIR}/blender)
  set_tests_properties(Blender.Addon PROPERTIES LABELS "python;gl" SKIP_RETURN_CODE 77
                       TIMEOUT 300)
  # Its screenshots (docs/blender.md), made by Blender with its interface drawn under
  # xvfb-run: each step's window shot, and simplify inking less than the sketch it merged.
  add_test(NAME Blender.Screenshots
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/screenshots.sh ${CMAKE_BINARY_DIR}/python
            ${CMAKE_CURRENT_BINARY_DIR}/blender-screenshots)
  set_tests_properties(Blender.Screenshots PROPERTIES LABELS "python;gl" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endif()

# Palettes at a given size beside the npm peers (bench/palette_quality.sh --check): depict's
# mean CIEDE2000 from every pixel to its nearest colour is no worse than colorthief's and
# node-vibrant's on each picture of the test data at N = 5, 8, 12. Skipped where the peers
# (scripts/install-deps.sh --bench) or the pictures are missing; left out of the sanitizer build
# (the palette code is the one PaletteData.* run there).
add_executable(palette_score ${PROJECT_SOURCE_DIR}/bench/palette_score.cpp)
target_link_libraries(palette_score PRIVATE depict depict_warnings)
if(NOT DEPICT_SANITIZE)
  add_test(NAME Data.PaletteQuality
    COMMAND bash ${PROJECT_SOURCE_DIR}/bench/palette_quality.sh ${CMAKE_BINARY_DIR} --check)
  set_tests_properties(Data.PaletteQuality PROPERTIES LABELS data SKIP_RETURN_CODE 77
    TIMEOUT 600 ENVIRONMENT "PALETTE_SCORE=$<TARGET_FILE:palette_score>")
endif()

# The gallery as a reader sees it (docs/demo.md): made whole at its default size, each picture
# under docs/images compared with the gallery item that names it, then the page opened in
# headless Chromium (every image and animation frame loads, no dead local link, no console
# error; a full-page screenshot beside it). Left out of the sanitizer build: it is the same
# code as CliDemo.* there, at four times the pixels.
if(NOT DEPICT_SANITIZE)
  add_test(NAME Gallery.DocsPictures
    COMMAND $<TARGET_FILE:depict_cli> demo -o ${CMAKE_CURRENT_BINARY_DIR}/gallery
            --docs-check ${PROJECT_SOURCE_DIR}/docs/images)
  set_tests_properties(Gallery.DocsPictures PROPERTIES LABELS gl TIMEOUT 900
                       FIXTURES_SETUP gallery)
  find_program(DEPICT_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME Gallery.Browser
    COMMAND ${DEPICT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_page.py
            ${CMAKE_CURRENT_BINARY_DIR}/gallery/index.html)
  set_tests_properties(Gallery.Browser PROPERTIES FIXTURES_REQUIRED gallery
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Every program the tests run: `make sanitize` builds just these (the studio's alias included
# when it is built, for the Viewer.* tests above).
add_custom_target(depict_test_programs)
add_dependencies(depict_test_programs depict_cli depict_tests depict_gl_tests depict_data_tests
                 palette_score)
foreach(name image style scene positions_cells scap svg simplify palette synth mesh motion)
  add_dependencies(depict_test_programs replay_${name})
endforeach()
if(TARGET depict_view)
  add_dependencies(depict_test_programs depict_view)
endif()
