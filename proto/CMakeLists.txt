# proto/ holds only the .proto files; this builds them into one library.
add_library(dfb_proto STATIC bulk.proto messages.proto)
target_link_libraries(dfb_proto PUBLIC protobuf::libprotobuf)
target_include_directories(dfb_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET dfb_proto IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(dfb_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
