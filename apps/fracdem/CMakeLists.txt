find_package(CLI11 REQUIRED)
add_executable(fracdem_cli main.cpp)
set_target_properties(fracdem_cli PROPERTIES OUTPUT_NAME fracdem)
target_link_libraries(fracdem_cli PRIVATE fracdem_internal CLI11::CLI11 fracdem_warnings)
