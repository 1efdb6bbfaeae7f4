# The preview-control walking engine (Kajita et al. 2003): the cart-table model, the ZMP preview
# controller with integral action, the footsteps, and the engine that runs them each cycle with the
# leg IK of common/motion/walk (no DDS, no MuJoCo).
naoloop_library(naoloop_preview_walk
  SOURCES cart_table.cpp preview_controller.cpp zmp_reference.cpp com_preview.cpp footstep_planner.cpp swing_trajectory.cpp
          capture_step.cpp zmp_observer.cpp walk_observer.cpp preview_walk_parameters.cpp step_queue.cpp preview_walk_engine.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_walk
  PRIVATE_LIBS naoloop_config naoloop_util)
