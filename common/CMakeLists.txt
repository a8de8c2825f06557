# common/: what every process shares. One library per subfolder, so a solver links only what
# it uses.

add_library(dfb_common_base STATIC log/log.cpp data/bulk.cpp)
target_include_directories(dfb_common_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfb_common_base PUBLIC fmt::fmt PRIVATE spdlog::spdlog dfb_warnings)

add_library(dfb_scene STATIC scene/schema.cpp scene/scene_keys.cpp scene/scene.cpp
                             scene/validate.cpp scene/reference.cpp)
target_link_libraries(dfb_scene PUBLIC dfb_common_base PRIVATE yaml-cpp dfb_warnings)
