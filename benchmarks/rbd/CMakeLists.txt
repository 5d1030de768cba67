# RBD update for Tron1; with MuJoCo available, the same quantities from MuJoCo 2.2.2 in the same
# run (ratio).
pedi_find_mujoco()
if(TARGET mujoco::mujoco)
  pedi_add_benchmark(bench_rbd SOURCES bench_rbd.cpp LIBS mujoco::mujoco)
  target_compile_definitions(bench_rbd PRIVATE PEDI_BENCH_HAS_MUJOCO=1)
else()
  pedi_add_benchmark(bench_rbd SOURCES bench_rbd.cpp)
endif()
