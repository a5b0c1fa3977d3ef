#pragma once
// One lexical token of the dictionary syntax.

#include <string>

#include "InputError.hpp"

namespace mps {

struct Token {
    enum class Kind { Word, String, Punct, End };

    Kind kind = Kind::End;
    std::string text;  // the word, the string without quotes, or the punctuation character
    SourceLocation where;

    bool isPunct(char c) const { return kind == Kind::Punct && text.size() == 1 && text[0] == c; }
    bool isWord() const { return kind == Kind::Word; }
    bool isEnd() const { return kind == Kind::End; }

    // How the token reads in an error message.
    std::string describe() const {
        switch (kind) {
            case Kind::End:
                return "end of file";
            case Kind::String:
                return "\"" + text + "\"";
            default:
                return "'" + text + "'";
        }
    }
};

}  // namespace mps
