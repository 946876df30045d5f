# One library for all tools. Sources are found by glob so that each concept
# can live in its own file without editing this list.
file(GLOB_RECURSE PAM_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pam STATIC ${PAM_LIB_SOURCES})
target_include_directories(pam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pam PUBLIC TETLIBRARY CGAL_DISABLE_ROUNDING_MATH_CHECK)
target_link_libraries(pam PUBLIC CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json ${TETGEN_LIBRARY} Threads::Threads)
