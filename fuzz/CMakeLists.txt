# libFuzzer targets (clang): `make fuzz` builds them with AddressSanitizer and runs each on its
# seed corpus in tests/fuzz_corpus/. Every input must end in success or a depict::Error —
# never a crash, a sanitizer report or an uncaught exception of another type.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEPICT_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
endif()
target_compile_options(depict PRIVATE -fsanitize=fuzzer-no-link,address)
target_link_options(depict PUBLIC -fsanitize=address)
foreach(name image style scene positions_cells scap svg simplify palette synth mesh motion)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE depict)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address)
endforeach()
