#pragma once
// The viewer page's template (render/web/viewer.html with viewer.css,
// viewer.js and uPlot inlined by render/web/inline_page.cmake at build time):
// generated into the build tree as viewer_template.cpp.
#include <string_view>

namespace vomcts::web {

/// The text in the template that page_html() replaces with the page's data.
inline constexpr std::string_view kViewerDataMarker = "@VOMCTS_DATA@";

/// The whole template, with kViewerDataMarker once.
std::string_view viewer_template();

}  // namespace vomcts::web
