# The HTML report's front-end files, embedded into deixis_report at build time:
# Vega, Vega-Lite and vega-embed (pinned in web/package.json + package-lock.json,
# installed into web/node_modules by scripts/install-deps) and the report's own
# script and style sheet (src/report/assets/) and the page template
# (src/report/templates/). The page works offline because
# nothing is fetched when it is opened.
set(DEIXIS_WEB_DIR ${CMAKE_SOURCE_DIR}/web/node_modules CACHE PATH "npm packages of web/package.json (scripts/install-deps)")
set(deixis_web_libs
  vega_js      ${DEIXIS_WEB_DIR}/vega/build/vega.min.js
  vega_lite_js ${DEIXIS_WEB_DIR}/vega-lite/build/vega-lite.min.js
  vega_embed_js ${DEIXIS_WEB_DIR}/vega-embed/build/vega-embed.min.js)
set(deixis_web_inputs)
set(deixis_web_missing)
list(LENGTH deixis_web_libs n)
math(EXPR last "${n} - 1")
foreach(i RANGE 1 ${last} 2)
  list(GET deixis_web_libs ${i} f)
  list(APPEND deixis_web_inputs ${f})
  if(NOT EXISTS ${f})
    list(APPEND deixis_web_missing ${f})
  endif()
endforeach()
if(deixis_web_missing)
  list(JOIN deixis_web_missing "\n  " missing_text)
  message(FATAL_ERROR "The HTML report's pinned chart libraries are not installed:\n  ${missing_text}\n"
    "Run scripts/install-deps (it runs `npm ci --prefix web`), then configure again.")
endif()
set(deixis_web_versions "")
foreach(pkg vega vega-lite vega-embed)
  file(READ ${DEIXIS_WEB_DIR}/${pkg}/package.json pj)
  string(JSON v GET "${pj}" version)
  string(APPEND deixis_web_versions "${pkg} ${v}, ")
endforeach()
string(REGEX REPLACE ", $" "" deixis_web_versions "${deixis_web_versions}")

set(deixis_assets
  ${deixis_web_libs}
  report_js  ${CMAKE_SOURCE_DIR}/src/report/assets/report.js
  report_css ${CMAKE_SOURCE_DIR}/src/report/assets/report.css
  page_html  ${CMAKE_SOURCE_DIR}/src/report/templates/page.html)
set(deixis_assets_inputs)
list(LENGTH deixis_assets n)
math(EXPR last "${n} - 1")
foreach(i RANGE 1 ${last} 2)
  list(GET deixis_assets ${i} f)
  list(APPEND deixis_assets_inputs ${f})
endforeach()
set(deixis_assets_cpp ${CMAKE_BINARY_DIR}/generated/report_assets.cpp)
add_custom_command(
  OUTPUT ${deixis_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${deixis_assets_cpp}" "-DASSETS=${deixis_assets}"
          "-DVERSIONS=${deixis_web_versions}" -P ${CMAKE_SOURCE_DIR}/src/report/embed_assets.cmake
  DEPENDS ${deixis_assets_inputs} ${CMAKE_SOURCE_DIR}/src/report/embed_assets.cmake
  COMMENT "Embedding the report's scripts (${deixis_web_versions})"
  VERBATIM)
target_sources(deixis_report PRIVATE ${deixis_assets_cpp})
