# Fails if a C++ source of ours differs from what clang-format makes of it.
file(GLOB_RECURSE files ${ROOT}/core/*.cpp ${ROOT}/core/*.hpp ${ROOT}/agent/*.cpp
     ${ROOT}/agent/*.hpp ${ROOT}/groundstation/*.cpp ${ROOT}/groundstation/*.hpp
     ${ROOT}/app/*.cpp ${ROOT}/app/*.hpp ${ROOT}/tools/*.cpp ${ROOT}/tools/*.hpp ${ROOT}/tests/*.cpp
     ${ROOT}/tests/*.hpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${files}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format differences (run clang-format -i on these):\n${err}")
endif()
list(LENGTH files n)
message(STATUS "${n} files match .clang-format")
