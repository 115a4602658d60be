# Generates the topic types with fastddsgen (Fast DDS 2.9 flavour) into the build tree and
# compiles them into swarm_idl. Nothing generated is committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(SWARM_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/swarm.idl)
set(SWARM_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(SWARM_IDL_SOURCES)
foreach(idl ${SWARM_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  set(outputs
      ${SWARM_IDL_OUT}/swarm/msg/${stem}.cxx
      ${SWARM_IDL_OUT}/swarm/msg/${stem}.h
      ${SWARM_IDL_OUT}/swarm/msg/${stem}PubSubTypes.cxx
      ${SWARM_IDL_OUT}/swarm/msg/${stem}PubSubTypes.h
      ${SWARM_IDL_OUT}/swarm/msg/${stem}TypeObject.cxx
      ${SWARM_IDL_OUT}/swarm/msg/${stem}TypeObject.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARM_IDL_OUT}/swarm/msg
    COMMAND ${FASTDDSGEN} -replace -typeobject -d ${SWARM_IDL_OUT}/swarm/msg ${idl}
    COMMAND ${CMAKE_COMMAND} -DFILE=${SWARM_IDL_OUT}/swarm/msg/${stem}.cxx -P
            ${CMAKE_CURRENT_SOURCE_DIR}/unregister_in_constructors.cmake
    DEPENDS ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/unregister_in_constructors.cmake
    COMMENT "fastddsgen ${stem}.idl"
    VERBATIM)
  list(APPEND SWARM_IDL_SOURCES ${outputs})
endforeach()

add_library(swarm_idl STATIC ${SWARM_IDL_SOURCES})
add_library(swarm::idl ALIAS swarm_idl)
set_target_properties(swarm_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated headers include their siblings by bare name; consumers write <swarm/msg/swarm.h>.
target_include_directories(swarm_idl SYSTEM PUBLIC ${SWARM_IDL_OUT} ${SWARM_IDL_OUT}/swarm/msg)
target_link_libraries(swarm_idl PUBLIC fastrtps fastcdr)
