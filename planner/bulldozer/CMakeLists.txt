# The Bulldozer planner: its pipeline of named stages and the record of how a path was built.
bulldozer_planner_library(bulldozer DEPENDS core map paths field blocks fill optimizers
  PRIVATE_LIBS Threads::Threads)
