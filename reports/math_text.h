// Formulas quoted from the course's notes are written in TeX between dollar signs
// ("$s_{\text{Err}} = s_1 - s_3^{(0)}$"). A page never shows the TeX: in HTML a formula is
// Unicode with <sub>/<sup> (readable offline, from file://, without a script), in markdown
// plain text a person can read (s_Err = s_1 - s_3^(0)). Only text between a pair of dollar
// signs is read as TeX; a lone dollar (a quote cut between the two of a pair) is dropped,
// so no TeX delimiter ever shows.
#pragma once

#include <string>

namespace solverlab {

// `s` HTML-escaped, every $...$ and $$...$$ rendered as HTML (<sub>, <sup>, <b>, Unicode).
std::string html_text(const std::string& s);

// `s` with every $...$ and $$...$$ rendered as plain text (no backslash, brace or dollar).
std::string plain_text(const std::string& s);

}  // namespace solverlab
