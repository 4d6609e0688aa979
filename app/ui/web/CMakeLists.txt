# The web dashboard (docs/operator-ui.md): an HTTP + WebSocket server (Boost.Beast, header-only,
# with Boost.System) that serves the page in page/ and streams the operator snapshots to it.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The page's files, the report's chart module and the vendored uPlot, embedded at build time.
set(page_dir ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(report_dir ${PROJECT_SOURCE_DIR}/app/report)
set(web_assets
  ${page_dir}/index.html
  ${page_dir}/dashboard.js
  ${page_dir}/dashboard.css
  ${page_dir}/topview.js
  ${page_dir}/ar.html
  ${page_dir}/ar.js
  ${page_dir}/ar_math.js
  ${report_dir}/web/charts.js
  ${report_dir}/vendor/uplot/uPlot.iife.min.js
  ${report_dir}/vendor/uplot/uPlot.min.css)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp)
list(JOIN web_assets "|" web_assets_arg)  # a ';' would split the command's argument
add_custom_command(OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${web_assets_cpp}" "-DFILES=${web_assets_arg}"
          -DHEADER=app/ui/web/web_assets.hpp -DNAMESPACE=cellguard::ui::web -DFUNCTION=webAsset
          -P ${report_dir}/embed.cmake
  DEPENDS ${web_assets} ${report_dir}/embed.cmake
  COMMENT "Embedding the dashboard's web files" VERBATIM)

add_library(cellguard_ui_web
  ${web_assets_cpp}
  frame_json.cpp
  recording.cpp
  web_auth.cpp
  web_cli.cpp
  web_http.cpp
  web_server.cpp
  web_socket.cpp)
target_include_directories(cellguard_ui_web PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_ui_web
  PUBLIC cellguard_ui nlohmann_json::nlohmann_json
  PRIVATE Boost::system Threads::Threads cellguard_warnings)
# Beast's string_view is std::string_view, for every user of Beast that links this library (its
# tests' Beast client too: one definition of Beast's inline functions).
target_compile_definitions(cellguard_ui_web PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)
