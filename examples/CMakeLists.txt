# Example programs. api-example uses the public API only: it links the `fracdem` target, whose
# include path is include/ alone.
add_executable(api-example api_example.cpp)
target_link_libraries(api-example PRIVATE fracdem fracdem_warnings)
add_executable(caputo-demo caputo_demo.cpp)
target_link_libraries(caputo-demo PRIVATE fracdem_internal fracdem_warnings)
