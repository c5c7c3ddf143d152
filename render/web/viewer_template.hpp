#pragma once
// The pages' templates (render/web/viewer.html and dashboard.html with
// viewer.css, their script and uPlot inlined by render/web/inline_page.cmake at build time):
// generated into the build tree as viewer_template.cpp.
#include <string_view>

namespace vomcts::web {

/// The text in the template that page_html() replaces with the page's data.
inline constexpr std::string_view kViewerDataMarker = "@VOMCTS_DATA@";

/// The replay / compare / preview page, with kViewerDataMarker once.
std::string_view viewer_template();
/// The sweep dashboard page (`vomcts report DIR --html`), the same way.
std::string_view dashboard_template();

}  // namespace vomcts::web
