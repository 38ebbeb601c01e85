# The fracdem library: everything but the CLI. Sources are listed by folder (ARCHITECTURE.md).
add_library(fracdem STATIC
  fractional/mittag_leffler.cpp
  fractional/soe_kernel.cpp
  fractional/caputo.cpp
  fractional/caputo_direct.cpp
  fractional/caputo_fast.cpp
)
target_include_directories(fracdem
  PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# internal headers are used by tests and benchmarks through this target too
target_include_directories(fracdem PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fracdem PUBLIC fmt::fmt PRIVATE fracdem_warnings)
