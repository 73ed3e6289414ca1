# Benchmarks (Google Benchmark), each beside its baseline or peer in the same run:
#   toon frames:  toon vs Lambert shading, draw-only and with readback
#   PNG I/O:      depict (stb + sRGB<->linear float) vs OpenCV imencode/imdecode (8-bit), when
#                 OpenCV is installed (scripts/install-deps.sh --bench); OpenCV is used here only
#   X-Toon:       every detail map beside plain toon, three model sizes, two resolutions
#   colour:       CIEDE2000 vs CIE76 per million pairs
#   SVG:          reading real openclipart drawings (MB/s) vs the XML parse alone (pugixml)
#   lines:        line extraction per frame (200K triangles) vs its depth buffer and a toon frame
#   simplify:     line-drawing simplification, 500 to 5000 strokes, the real sketches
#   palette:      palette extraction at 512² and 2048² vs OpenCV's pyrMeanShiftFiltering; the
#                 quality against colorthief and node-vibrant is palette_quality.sh's
#   synth:        stroke-pattern synthesis, 2D 1 000 and 10 000 elements (3 rings), 1D 100 (5 rings)
#   patterns:     the dynamic-pattern similarity fit (500 samples) and a whole object fit
#   outputs:      a 1080p frame with every pass beside it without; EXR / PNG writing of the
#                 passes; MP4 encoding of 100 frames at 720p through ffmpeg
#   painterly:    anchor selection (200K triangles) vs projecting every particle; painted frames
#                 at 800×600 (strokes per second) beside a toon frame
find_package(benchmark REQUIRED)
# Debian's per-module OpenCV -dev packages ship headers and libraries without the CMake config
# (that comes with the big libopencv-dev), so look for the three modules used directly.
find_path(OPENCV_INCLUDE_DIR opencv2/imgcodecs.hpp PATH_SUFFIXES opencv4)
find_library(OPENCV_CORE_LIB opencv_core)
find_library(OPENCV_IMGCODECS_LIB opencv_imgcodecs)
find_library(OPENCV_IMGPROC_LIB opencv_imgproc)
if(OPENCV_INCLUDE_DIR AND OPENCV_CORE_LIB AND OPENCV_IMGCODECS_LIB AND OPENCV_IMGPROC_LIB)
  set(OpenCV_FOUND TRUE)
  set(OpenCV_INCLUDE_DIRS ${OPENCV_INCLUDE_DIR})
  set(OpenCV_LIBS ${OPENCV_IMGCODECS_LIB} ${OPENCV_IMGPROC_LIB} ${OPENCV_CORE_LIB})
  message(STATUS "bench: OpenCV found, PNG and mean-shift peer benchmarks enabled")
else()
  message(STATUS "bench: OpenCV not found (scripts/install-deps.sh --bench), PNG peer skipped")
endif()

add_executable(depict_bench bench_main.cpp bench_outputs.cpp bench_painterly.cpp bench_toon.cpp bench_xtoon.cpp bench_image_io.cpp bench_color.cpp
  bench_svg.cpp bench_lines.cpp bench_simplify.cpp bench_palette.cpp bench_synth.cpp
  bench_patterns.cpp)
target_link_libraries(depict_bench PRIVATE depict depict_warnings benchmark::benchmark
                      PkgConfig::EPOXY pugixml::pugixml)
target_compile_definitions(depict_bench PRIVATE DEPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# How well a palette describes a picture (mean CIEDE2000 to the nearest colour), for
# palette_quality.sh's comparison with the npm peers.
if(NOT TARGET palette_score)  # the tests build it too (Data.PaletteQuality)
  add_executable(palette_score palette_score.cpp)
  target_link_libraries(palette_score PRIVATE depict depict_warnings)
endif()
if(OpenCV_FOUND)
  target_link_libraries(depict_bench PRIVATE ${OpenCV_LIBS})
  target_include_directories(depict_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(depict_bench PRIVATE DEPICT_BENCH_OPENCV=1)
endif()
