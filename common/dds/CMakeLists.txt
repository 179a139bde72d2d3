# SPDX-License-Identifier: Apache-2.0
# hrvo::dds: thin typed wrappers over Fast DDS (participant from an XML profile, Writer<T>,
# Reader<T>, status events). The only library besides the services that includes Fast DDS.

add_library(hrvo_dds
  src/endpoint_cores.cpp
  src/id_filter.cpp
  src/participant.cpp
  src/shared_memory.cpp
  src/time.cpp
  src/typed_endpoints.cpp
)
add_library(hrvo::dds ALIAS hrvo_dds)
target_include_directories(hrvo_dds PUBLIC include PRIVATE src)
target_link_libraries(hrvo_dds
  PUBLIC hrvo::base hrvo::msgs fastrtps hrvo::dds_settings
  PRIVATE hrvo::log hrvo::sys
)
hrvo_target_warnings(hrvo_dds)

if(HRVO_BUILD_TESTS)
  hrvo_add_test(dds_test
    SOURCES test/time_test.cpp test/qos_profiles_test.cpp
            test/in_process_test.cpp test/shared_memory_test.cpp test/id_filter_test.cpp
    LIBS hrvo::dds)
  target_compile_definitions(dds_test PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
  target_include_directories(dds_test PRIVATE src)  # id_filter.h: the filter's byte reading
endif()

if(HRVO_BUILD_BENCHMARKS)
  hrvo_add_benchmark(dds_latency_bench SOURCES bench/latency_bench.cpp LIBS hrvo::dds)
  target_compile_definitions(dds_latency_bench PRIVATE HRVO_DDS_QOS_FILE="${HRVO_DDS_QOS_FILE}")
endif()
