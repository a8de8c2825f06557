add_library(dfb_substitute_options STATIC options.cpp)
target_include_directories(dfb_substitute_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_substitute_options PUBLIC dfb_common_base
                      PRIVATE dfb_scene yaml-cpp dfb_warnings)
