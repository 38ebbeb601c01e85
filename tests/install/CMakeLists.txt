# A project outside fracdem's tree that uses the installed package: find_package(fracdem) and the
# imported target alone (tests/install/test_install.sh builds it against a fresh install).
cmake_minimum_required(VERSION 3.25)
project(fracdem_user LANGUAGES CXX)
find_package(fracdem 0.1 REQUIRED)
add_executable(user ${FRACDEM_EXAMPLE})
target_link_libraries(user PRIVATE fracdem::fracdem)
