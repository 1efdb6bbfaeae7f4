# MRPT's Monte Carlo localization on the field: the benchmark's baseline. MRPT (libmrpt-slam-dev 2.5) is
# linked privately and its headers are read only by mrpt_mcl.cpp: nothing that includes mrpt_mcl.h
# sees them. Its imported include directories are system ones (its warnings are not the project's).
find_package(mrpt-slam 2.5 REQUIRED)
naoloop_library(naoloop_mrpt_mcl
  SOURCES mrpt_mcl.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_field naoloop_percepts naoloop_amcl
  PRIVATE_LIBS mrpt::slam)
