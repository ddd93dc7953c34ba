# sf::core — plain C++20: no GL, no windowing. Each module lists its own sources in
# src/<module>/sources.cmake (explicit lists, no globbing).
set(SF_CORE_SOURCES "")
foreach(module base scene focus style colour io importance compose lines frame eval video anim studio)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/sources.cmake)
  endif()
endforeach()
list(TRANSFORM SF_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)

add_library(sf_core STATIC ${SF_CORE_SOURCES})
add_library(sf::core ALIAS sf_core)
target_compile_features(sf_core PUBLIC cxx_std_20)
target_include_directories(sf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(sf_core PRIVATE SF_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(sf_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json ${OpenCV_LIBS} TBB::tbb
  PRIVATE assimp::assimp Threads::Threads sf::warnings)
target_include_directories(sf_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
set_target_properties(sf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(sf_core PRIVATE PkgConfig::LIBAV PkgConfig::XXHASH)
