#pragma once
// Splits dictionary text into tokens: words, "strings" and the punctuation
// { } ( ) [ ] ;  —  skipping whitespace, // and /* */ comments.

#include <string>

#include "Token.hpp"

namespace mps {

class Tokenizer {
  public:
    // Reads the whole file; throws InputError if it cannot be opened.
    explicit Tokenizer(const std::string& path);
    Tokenizer(const std::string& name, std::string text);

    Token next();
    const Token& peek();
    const std::string& file() const { return file_; }

  private:
    Token scan();
    void skipSpaceAndComments();
    SourceLocation here() const { return {file_, line_}; }

    std::string file_;
    std::string text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    bool havePeeked_ = false;
    Token peeked_;
};

}  // namespace mps
