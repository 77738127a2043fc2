# libFuzzer harnesses, one executable each (scripts/fuzz.sh runs them);
# `fuzzers` builds them all.
add_custom_target(fuzzers)
foreach(name fuzz_region_spec fuzz_cli_options fuzz_model_reader fuzz_pipeline)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE car_tools)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers ${name})
endforeach()
