# Shared command-line plumbing (flags, error line, exit codes) for every tool.
file(GLOB PAM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(pam_cli STATIC ${PAM_CLI_SOURCES})
target_include_directories(pam_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pam_cli PUBLIC pam CLI11::CLI11)

# Each tools/<name>/ with a main.cpp becomes build/bin/<name>.
file(GLOB PAM_TOOL_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${PAM_TOOL_DIRS})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name STREQUAL "common" AND EXISTS ${dir}/main.cpp)
    file(GLOB tool_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    add_executable(${name} ${tool_sources})
    target_link_libraries(${name} PRIVATE pam_cli)
  endif()
endforeach()
