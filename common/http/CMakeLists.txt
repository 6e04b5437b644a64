# crewsim::http — the gateway's HTTP server on GNU libmicrohttpd (Debian libmicrohttpd-dev)
# and the gateway's URL scheme. No DDS: the apps serve their pages through it, and the
# fuzz build (no transport) fuzzes it over loopback sockets (tests/fuzz/fuzz_http_request.cc).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd>=0.9.75)
add_library(crewsim_http STATIC src/http_server.cc src/gateway_paths.cc)
add_library(crewsim::http ALIAS crewsim_http)
target_include_directories(crewsim_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crewsim_http PUBLIC crewsim::util Threads::Threads PRIVATE PkgConfig::MHD crewsim_warnings)
