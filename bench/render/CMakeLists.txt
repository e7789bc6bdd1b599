# ikb::render — off-screen renders (OSMesa) of a run: PNG frames, a still, an MP4 through ffmpeg.
# OSMesa and zlib are found in the top-level CMakeLists.txt (IKB_WITH_RENDER).
add_library(ikb_render src/png.cpp src/renderer.cpp src/render_run.cpp)
add_library(ikb::render ALIAS ikb_render)
target_include_directories(ikb_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(ikb_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(ikb_render PUBLIC ikb::runner ikb::sim mujoco::mujoco
  PRIVATE ${OSMESA_LIBRARY} ZLIB::ZLIB ikb::options)
ikb_precompile(ikb_render ${IKB_PCH_RUNNER})
