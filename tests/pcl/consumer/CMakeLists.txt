# An out-of-tree user of the installed package, built by consumer_test.sh
# against a fresh `cmake --install` prefix: what the README tells a user to
# write, nothing more.
cmake_minimum_required(VERSION 3.16)
project(powercrust_consumer LANGUAGES CXX)

find_package(PowerCrust REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE PowerCrust::pcl)
