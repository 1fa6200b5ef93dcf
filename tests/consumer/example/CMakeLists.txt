# A separate project that uses an installed frenetkit the way a user would.
cmake_minimum_required(VERSION 3.20)
project(frenetkit_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

find_package(frenetkit 0.1 CONFIG REQUIRED)
# Guard against testing the wrong copy (a system-wide install, say).
if(DEFINED FK_EXPECT_PREFIX)
  string(FIND "${frenetkit_DIR}" "${FK_EXPECT_PREFIX}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "found frenetkit in ${frenetkit_DIR}, not under ${FK_EXPECT_PREFIX}")
  endif()
endif()

add_executable(fk_consumer main.c)
target_compile_options(fk_consumer PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fk_consumer PRIVATE frenetkit::frenetkit)
