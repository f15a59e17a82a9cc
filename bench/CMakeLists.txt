# Benchmarks: run by hand (never in CI), results recorded in bench/RESULTS.md.
# Each bench_<name>.cpp is one executable in build/bin/; bench_<name>_torch.cpp ones need LibTorch,
# bench_<name>_cuda.cpp ones a CUDA build.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_source IN LISTS _bench_sources)
  get_filename_component(_name ${_source} NAME_WE)
  if((_name MATCHES "_torch$" AND NOT DANCEPRO_WITH_TORCH) OR
     (_name MATCHES "_cuda$" AND NOT DANCEPRO_WITH_CUDA))
    continue()
  endif()
  add_executable(${_name} ${_source})
  target_link_libraries(${_name} PRIVATE dancepro dancepro_warnings nlohmann_json::nlohmann_json)
  if(_name MATCHES "_torch$")
    target_link_libraries(${_name} PRIVATE dancepro_torch)
    dancepro_torch_header(${_name})
  endif()
endforeach()
