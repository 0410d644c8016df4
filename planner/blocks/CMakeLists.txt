# The field cut into blocks, their neighbours and the block descent.
bulldozer_planner_library(blocks DEPENDS core)
