add_executable(caputo-demo caputo_demo.cpp)
target_link_libraries(caputo-demo PRIVATE fracdem_internal fracdem_warnings)
