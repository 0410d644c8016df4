# The potential field: Euclidean attraction and Gaussian repulsion over the whole map.
bulldozer_planner_library(field DEPENDS core PRIVATE_LIBS opencv_imgproc)
