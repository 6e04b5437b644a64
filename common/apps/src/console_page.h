// The coach console's page (one self-contained HTML file, no external resource): it
// reads /events (Server-Sent Events, one ConsoleState JSON snapshot per event), falls
// back to polling /state.json, and draws the course with every boat in its lane, the
// boats' table, each crew seat's last stroke and the session's processes.
// The page is common/apps/www/console.html; the build compiles it in as a raw string literal
// (common/apps/www/embed_page.cmake), so the function returns that file's text.
#pragma once

namespace crewsim::apps {
const char* ConsolePageHtml();
}  // namespace crewsim::apps
