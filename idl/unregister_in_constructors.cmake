# fastddsgen -typeobject makes every generated constructor call register<idl>Types(), which
# adds every type object of the file to Fast DDS's factory again: ~30 map insertions for each
# sample built, and for each Point2 of a region. It was a quarter of an agent's CPU with ten
# agents. The comms layer registers the types once, before its participant exists (and before
# any sample is built), so the calls in the constructors go. Run with -DFILE=<stem>.cxx.
file(READ ${FILE} text)
string(REGEX REPLACE "\n    // Just to register all known types\n    register[A-Za-z0-9_]*Types\\(\\);\n"
       "\n    // Types are registered once, by swarm::comms::Node (idl/CMakeLists.txt).\n"
       out "${text}")
string(REGEX MATCH "\n    register[A-Za-z0-9_]*Types\\(\\);\n" left "${out}")
if(left)
  message(FATAL_ERROR "${FILE}: a registration call is left in the generated code")
endif()
file(WRITE ${FILE} "${out}")
