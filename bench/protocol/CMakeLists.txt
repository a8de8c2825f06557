add_executable(exchange_bench exchange_bench.cpp)
target_link_libraries(exchange_bench PRIVATE dfb_participant dfb_protocol PkgConfig::ZMQ
                                             dfb_warnings)
