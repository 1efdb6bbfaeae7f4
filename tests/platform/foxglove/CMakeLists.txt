# naoloop view and the Foxglove native channels, checked by an independent Node.js client.
# The client runs from the build tree, where deploy/setup.sh installs its npm packages (`npm ci`
# beside the copied package-lock.json).
set(NAOLOOP_FOXGLOVE_JS_DIR ${CMAKE_CURRENT_BINARY_DIR}/js)
foreach(name package.json package-lock.json)
  configure_file(js/${name} ${NAOLOOP_FOXGLOVE_JS_DIR}/${name} COPYONLY)
endforeach()
