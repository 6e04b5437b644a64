# crewsim::apps — the service processes of a live session over DDS (station,
# integrator, opponents, race) and `crewsim launch`. Each app is a class with
# Run()/Stop(); the crewsim subcommands are thin mains around them. The
# conversions to and from crewsim::msg are crewsim::convert (common/convert).
file(GLOB apps_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
# The gateway's pages: plain HTML files in www/, compiled in as raw string literals.
set(apps_www ${CMAKE_CURRENT_SOURCE_DIR}/www)
foreach(page console rig)
  string(SUBSTRING ${page} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${page} 1 -1 rest)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/gen/${page}_page_html.cc)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${apps_www}/${page}.html -DOUT=${out}
      -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/src/${page}_page.h -DFUNC=${first}${rest}PageHtml
      -P ${apps_www}/embed_page.cmake
    DEPENDS ${apps_www}/${page}.html ${apps_www}/embed_page.cmake
    COMMENT "Embedding www/${page}.html"
    VERBATIM)
  list(APPEND apps_sources ${out})
endforeach()
add_library(crewsim_apps STATIC ${apps_sources})
add_library(crewsim::apps ALIAS crewsim_apps)
target_include_directories(crewsim_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crewsim_apps PUBLIC crewsim::convert crewsim::session crewsim::race crewsim::sim crewsim::transport
  crewsim::transport_backends crewsim::security crewsim::http PRIVATE crewsim_warnings)
