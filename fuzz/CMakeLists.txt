# libFuzzer target for the scene language (parser and evaluator), built on
# its own with clang, since -fsanitize=fuzzer needs it:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz
#   fuzz/run.sh build-fuzz 300      # seeds from POV-Ray's example scenes, 300 s
cmake_minimum_required(VERSION 3.20)
project(vermeer_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(pegtl REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
set(root "${CMAKE_CURRENT_SOURCE_DIR}/..")
file(GLOB lang_sources "${root}/lang/src/*.cpp")
add_executable(fuzz_lang fuzz_lang.cpp ${lang_sources})
target_include_directories(fuzz_lang PRIVATE "${root}/lang/include" "${root}/lang/src" "${root}/kernel/include")
target_link_libraries(fuzz_lang PRIVATE taocpp::pegtl glm::glm Threads::Threads)
target_compile_options(fuzz_lang PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_lang PRIVATE -fsanitize=fuzzer,address,undefined)
