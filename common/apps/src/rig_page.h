// The rig display's page (`crewsim gateway`, /rig/CREW/SEAT): what a rower on an erg looks
// at, readable from 2 m. One self-contained HTML file (2-D canvas, no external resource):
// it reads /rig/CREW/SEAT/events (one RigJson snapshot per event; falls back to polling
// /rig/CREW/SEAT.json) and draws, interpolating between snapshots: the course with every
// boat of the race in its lane to scale (the whole course and a near view around this
// boat), distance to go, split, rate, elapsed time, place and margin, the stroke seat's
// catch as a beat with this rower's offset from it, and the last stroke's force curve
// against the crew's mean.
// The page is common/apps/www/rig.html; the build compiles it in as a raw string literal
// (common/apps/www/embed_page.cmake), so the function returns that file's text.
#pragma once

namespace crewsim::apps {
const char* RigPageHtml();
}  // namespace crewsim::apps
