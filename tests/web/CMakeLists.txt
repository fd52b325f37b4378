# The web page's C++ model (web/src: the paste parser, the request handler, the "copy as"
# snippets), compiled natively so the Release and sanitizer builds test it too. The
# WebAssembly build of the same code is tested by scripts/test_web.sh (docs/web.md).
set(_gimbal_web_src ${PROJECT_SOURCE_DIR}/web/src)
gimbal_add_test(test_web_model
  SOURCES test_web_model.cpp ${_gimbal_web_src}/page.cpp ${_gimbal_web_src}/paste.cpp
          ${_gimbal_web_src}/snippets.cpp ${_gimbal_web_src}/identify_panel.cpp
          ${_gimbal_web_src}/pose_frames.cpp ${PROJECT_SOURCE_DIR}/apps/cli/rep.cpp
          ${PROJECT_SOURCE_DIR}/apps/cli/pose_rep.cpp)
target_include_directories(test_web_model PRIVATE ${_gimbal_web_src} ${PROJECT_SOURCE_DIR}/apps/cli)
