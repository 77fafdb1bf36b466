# libFuzzer harnesses (docs/reliability.md): built only with DUSTFLOW_FUZZ=ON and clang, which
# instruments dustflow_lib for coverage (-fsanitize=fuzzer-no-link) with ASan + UBSan.
#   tests/fuzz/run.sh          builds them in build-fuzz/ and runs each for 60 s
set(DUSTFLOW_FUZZ_TARGETS fuzz_config fuzz_pluto_grid fuzz_pluto_list fuzz_pluto_dump fuzz_lnk
    fuzz_field_ascii fuzz_field_netcdf fuzz_toml_structure)
add_custom_target(dustflow_fuzzers)
foreach(target IN LISTS DUSTFLOW_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dustflow_lib)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # where fuzz_field_netcdf finds its committed seed (the unit suite defines the same)
  target_compile_definitions(${target} PRIVATE DUSTFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(dustflow_fuzzers ${target})
endforeach()
