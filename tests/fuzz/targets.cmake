# The fuzz targets (tests/fuzz/<name>_fuzz.cpp, corpus/<name>/): the libFuzzer build
# (tests/fuzz/CMakeLists.txt) and the corpus replay of the ordinary suite (tests/CMakeLists.txt).
set(BULLDOZER_FUZZ_TARGETS
  frame_decoder mission_receiver mission_uploader path_csv movingai_map movingai_scen
  ros_map image_map scenario mission_file)
