#include "lang/lexer.h"

#include <gtest/gtest.h>

namespace lobe {
namespace {

struct Lexed {
    SourceManager sm;
    Diagnostics diags{sm};
    LexResult result;
    explicit Lexed(const std::string& text) { result = lex(sm, sm.add("t.lobe", text), diags); }
    std::vector<Tok> kinds() const {
        std::vector<Tok> k;
        for (const auto& t : result.tokens) k.push_back(t.kind);
        return k;
    }
    std::string text(size_t i) const { return std::string(sm.text(result.tokens[i].span)); }
};

TEST(Lexer, PunctuatorsAreMaximalMunch) {
    Lexed l("a+=b++ && c<=d != e || !f ^^ g");
    std::vector<Tok> want = {Tok::Ident,  Tok::PlusEq,     Tok::Ident,    Tok::PlusPlus,
                             Tok::AmpAmp, Tok::Ident,      Tok::LessEq,   Tok::Ident,
                             Tok::BangEq, Tok::Ident,      Tok::PipePipe, Tok::Bang,
                             Tok::Ident,  Tok::CaretCaret, Tok::Ident,    Tok::Eof};
    EXPECT_EQ(l.kinds(), want);
    EXPECT_FALSE(l.diags.has_errors());
}

TEST(Lexer, NumbersIntAndFloatForms) {
    Lexed l("1 0x1F 1.0 1. .5 1e3 2.5e-2 3f 4.0F");
    std::vector<Tok> want = {Tok::IntLit,   Tok::IntLit,   Tok::FloatLit, Tok::FloatLit, Tok::FloatLit,
                             Tok::FloatLit, Tok::FloatLit, Tok::FloatLit, Tok::FloatLit, Tok::Eof};
    EXPECT_EQ(l.kinds(), want);
    EXPECT_EQ(l.text(4), ".5");
    EXPECT_FALSE(l.diags.has_errors());
}

TEST(Lexer, KeywordsVersusIdentifiers) {
    Lexed l("material materials color colour for light in lights");
    std::vector<Tok> want = {Tok::KwMaterial, Tok::Ident, Tok::KwColor,  Tok::Ident, Tok::KwFor,
                             Tok::Ident,      Tok::KwIn,  Tok::KwLights, Tok::Eof};
    EXPECT_EQ(l.kinds(), want);
}

TEST(Lexer, CommentsAreSkippedAndLineCommentsKept) {
    Lexed l("a // first\n/* block\n comment */ b // second");
    ASSERT_EQ(l.kinds(), (std::vector<Tok>{Tok::Ident, Tok::Ident, Tok::Eof}));
    ASSERT_EQ(l.result.comments.size(), 2u);
    EXPECT_EQ(l.sm.text(l.result.comments[0].text), "first");
    EXPECT_EQ(l.sm.text(l.result.comments[1].text), "second");
}

TEST(Lexer, ErrorsHaveLocations) {
    Lexed l("a @ b\n/* never closed");
    ASSERT_EQ(l.diags.error_count(), 2);
    std::string out = l.diags.render_to_string();
    EXPECT_NE(out.find("t.lobe:1:3: error: unexpected character '@'"), std::string::npos) << out;
    EXPECT_NE(out.find("t.lobe:2:1: error: unterminated block comment"), std::string::npos) << out;
}

TEST(Lexer, BadSuffixAndExponent) {
    Lexed l("1.0x 2e");
    EXPECT_EQ(l.diags.error_count(), 2);
}

TEST(Lexer, SpansAreByteRanges) {
    Lexed l("  vec3  x");
    EXPECT_EQ(l.result.tokens[0].span.begin, 2u);
    EXPECT_EQ(l.result.tokens[0].span.end, 6u);
    EXPECT_EQ(l.sm.line_col(l.result.tokens[1].span.file, l.result.tokens[1].span.begin).col, 9u);
}

} // namespace
} // namespace lobe
