# Plots and video from a run's output files: figures drawn once into a
# canvas, replayed by OpenCV (PNG, video) and cairo (SVG, PDF), text in
# DejaVu Sans. Reads only files; depends on core for its error types.
add_library(tandem_render
  campaign_plots.cpp
  cell_plots.cpp
  chart.cpp
  figure_file.cpp
  fonts.cpp
  raster.cpp
  vector.cpp
  plots.cpp
  render.cpp
  run_data.cpp
  string_plot.cpp
  plot_window.cpp
  html_report.cpp
  results_table.cpp
  table_file.cpp
  trace_plots.cpp
  video.cpp)
tandem_expose_headers(tandem_render)
target_link_libraries(tandem_render
  PUBLIC tandem_core ${OpenCV_LIBS}
  PRIVATE tandem_warnings nlohmann_json::nlohmann_json PkgConfig::CAIRO PkgConfig::FREETYPE)
target_compile_definitions(tandem_render PRIVATE TANDEM_FONT_DIR="${TANDEM_FONT_DIR}")
target_include_directories(tandem_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
