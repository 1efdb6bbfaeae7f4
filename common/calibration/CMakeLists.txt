# The calibration system: camera model, the problem and its solver, marker vision, wire conversions, offsets, the template rig, pose planning, the report.
add_subdirectory(camera)
add_subdirectory(core)
add_subdirectory(vision)
add_subdirectory(wire)
add_subdirectory(offsets)
add_subdirectory(rig)
add_subdirectory(pose_planning)
add_subdirectory(report)
