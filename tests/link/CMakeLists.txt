cmake_policy(SET CMP0110 NEW)  # test names are sentences
# Tests of the link frame format (include/auvlos/link): Catch2 in C++, and a C99 program
# built with strict flags, so the header is proven as C too (a C firmware image includes it).
auvlos_add_catch_test(test_link SOURCES test_link.cpp)

add_executable(link_c99 link_c99.c)
target_include_directories(link_c99 PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(link_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
auvlos_set_warnings(link_c99)
target_compile_options(link_c99 PRIVATE -Werror)
add_test(NAME "link_c99 frames, corrupts and parses a NAV and a COMMAND in C99" COMMAND link_c99)
