#include "core/signs/text_match.hpp"

#include <gtest/gtest.h>

namespace floorcue {
namespace {

TEST(TextMatch, FoldingForgivesCaseSpacesAndOcrConfusions) {
  EXPECT_EQ(fold_text("Office 101"), fold_text("0FFICE-lOl"));
  EXPECT_EQ(fold_text("Room 5"), fold_text("room s"));
  EXPECT_NE(fold_text("Room 5"), fold_text("Room 6"));
  EXPECT_DOUBLE_EQ(text_similarity("Office 101", "0ffice lOl"), 1.0);
}

TEST(TextMatch, SimilarityIsOneMinusTheEditDistanceShare) {
  // "office10" against "office101": one insertion in nine characters.
  EXPECT_NEAR(text_similarity("Office 10", "Office 101"), 1.0 - 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(text_similarity("Kitchen", "Kitchn"), 1.0 - 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(text_similarity("ffice 1", "Office 101"), 1.0 - 3.0 / 9.0, 1e-12);  // a partial read
  EXPECT_LT(text_similarity("EXIT", "Office 101"), 0.2);
  EXPECT_DOUBLE_EQ(text_similarity("", "Office"), 0.0);
  EXPECT_DOUBLE_EQ(text_similarity("Kitchen", "Kitchen"), text_similarity("Kitchen", "Kitchen"));
  EXPECT_DOUBLE_EQ(text_similarity("Office 101", "Office 102"), text_similarity("Office 102", "Office 101"));
}

TEST(TextMatch, PaperRuleIsSubstringOrEveryWord) {
  EXPECT_TRUE(paper_text_match("Room 1", "Room 1"));
  EXPECT_TRUE(paper_text_match("Room1", "Room 1"));          // every word of the name is in it
  EXPECT_TRUE(paper_text_match("<- Room 1 ->", "Room 1"));   // the name is a substring
  EXPECT_TRUE(paper_text_match("Room 10", "Room 1"));        // short names match longer signs
  EXPECT_FALSE(paper_text_match("room 1", "Room 1"));        // case matters
  EXPECT_FALSE(paper_text_match("R00m 1", "Room 1"));        // confusions are not forgiven
  EXPECT_FALSE(paper_text_match("Room 1", ""));
}

TEST(TextMatch, PaperRuleDropsANameContainedInAnotherMatch) {
  const std::vector<std::string> names{"Room 1", "Room 10", "Kitchen"};
  EXPECT_EQ(paper_text_matches("Room 10", names), (std::vector<size_t>{1}));
  EXPECT_EQ(paper_text_matches("Room 1", names), (std::vector<size_t>{0}));
  EXPECT_TRUE(paper_text_matches("Lab", names).empty());
}

}  // namespace
}  // namespace floorcue
