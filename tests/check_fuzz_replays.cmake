# Replays the slowest runs a fuzz verdict lists (FUZZ_JSON) with swarm_sim (SWARM_SIM): each
# scenario file must be there and give the same search time again, so the outliers the
# percentiles hide can be flown and looked at.
file(READ ${FUZZ_JSON} verdict)
string(JSON n LENGTH "${verdict}" slowest_runs)
if(n EQUAL 0)
  message(FATAL_ERROR "${FUZZ_JSON}: no slowest_runs")
endif()
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON file GET "${verdict}" slowest_runs ${i} scenario_file)
  string(JSON seed GET "${verdict}" slowest_runs ${i} seed)
  string(JSON search GET "${verdict}" slowest_runs ${i} search_s)
  execute_process(COMMAND ${SWARM_SIM} --scenario ${file} --seed ${seed} --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "replay of seed ${seed} (${file}) exited ${rc}:\n${err}")
  endif()
  string(JSON again GET "${out}" search_complete_s)
  if(NOT again STREQUAL search)
    # Both are printed by the same code from the same double; a difference is a replay that
    # does not replay.
    message(FATAL_ERROR "seed ${seed}: the fuzz run's search took ${search} s, its replay ${again} s")
  endif()
endforeach()
message(STATUS "${n} slowest runs replayed with the same search time")
