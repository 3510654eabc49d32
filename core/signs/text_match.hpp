#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace floorcue {

// Text as a recogniser's confusions cannot tell apart: lower case, letters and digits only,
// and each group of look-alike characters folded to one (0/o, 1/l/i, 5/s, 8/b, 2/z).
[[nodiscard]] std::string fold_text(std::string_view text);

// Similarity of a read string and a sign's text in [0, 1]: 1 - edit distance / the longer
// length, on fold_text() of both. 1 = the same up to case, spaces, punctuation and confusions.
[[nodiscard]] double text_similarity(std::string_view read, std::string_view sign);

// The paper's code's rule (PlaceRecognition::Match, ../shared/notes/reference-implementation.md):
// a read matches a name when the name is a substring of it, or when every space-separated
// word of the name is. Case and confusions matter.
[[nodiscard]] bool paper_text_match(std::string_view read, std::string_view name);

// The names (indices into `names`) that paper_text_match() the read, less those contained in
// another matched name ("Room 1" is dropped when "Room 10" also matches), as the paper's code
// drops one of two matches where one contains the other.
[[nodiscard]] std::vector<size_t> paper_text_matches(std::string_view read, const std::vector<std::string>& names);

}  // namespace floorcue
