add_executable(caputo-demo caputo_demo.cpp)
target_link_libraries(caputo-demo PRIVATE fracdem fracdem_warnings)
