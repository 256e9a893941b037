#pragma once

#include <string>

namespace tandem {

// Text for an XML or HTML document, in an element or a quoted attribute:
// &, <, > and " as entities (the run's .sumocfg and routes, the HTML pages).
std::string EscapeMarkup(const std::string& text);

}  // namespace tandem
