# The preview-control walking engine (Kajita et al. 2003): the cart-table model and the ZMP preview
# controller with integral action (no DDS, no MuJoCo).
naoloop_library(naoloop_preview_walk
  SOURCES cart_table.cpp preview_controller.cpp zmp_reference.cpp com_preview.cpp footstep_planner.cpp swing_trajectory.cpp
          capture_step.cpp zmp_observer.cpp
  PUBLIC_LIBS Eigen3::Eigen)
