# exitflow-render: movies of a run (MP4, poster PNG, GIF) from its CSV frames; the workflow's movie rules
# (workflow/rules/movies.smk) run it. Cairo (Debian libcairo2-dev) draws the frames in-process and
# ffmpeg encodes them (render.cpp says why).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(exitflow-render render.cpp)
target_link_libraries(exitflow-render PRIVATE PkgConfig::CAIRO fmt::fmt)
