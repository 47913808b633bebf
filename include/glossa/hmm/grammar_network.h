// SPDX-License-Identifier: GPL-3.0-or-later
// A word network from HTK's grammar notation, as HParse builds it.
//
// The notation (the HTK book's HParse): variables `$name = expression ;` before the main
// expression in parentheses; an expression is alternatives `a | b`, each a sequence of factors:
// a word, `$name`, `( e )`, `[ e ]` (optional), `{ e }` (zero or more), `< e >` (one or more).
// A word may carry an output symbol, `word%out` (or `word%%`, none), which the network does
// not keep (HParse writes it only into a dictionary of its version 1 mode). Comments are
// `/* ... */`, and `\` escapes the next character of a word.
//
// The network is HParse's own: its glue nodes removed as HParse removes them, a null node
// wherever a set of successors is shared, null start and end nodes, and the nodes and arcs
// numbered as HParse numbers them, so the SLF is HParse's byte for byte. A node's arcs out
// each have the log of one over their number, what HParse -l writes. HParse's triphone loops
// (`<< e >>`) and its version 1 mode (WD_BEGIN/WD_END) are not taken.
#pragma once
#include <string>
#include <string_view>

#include "glossa/hmm/word_network.h"

namespace glossa::hmm {

// `where` names the text in errors ("FILE"); throws glossa::Error with the line and column of
// the first fault: a factor expected, a bracket not closed, a variable not defined, text after
// the main expression.
WordNetwork network_from_grammar(std::string_view text, const std::string& where);

}  // namespace glossa::hmm
