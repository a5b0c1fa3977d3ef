#include "Tokenizer.hpp"

#include <fstream>
#include <sstream>

namespace mps {

namespace {
bool isPunctChar(char c) {
    return c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ';';
}
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

Tokenizer::Tokenizer(const std::string& path) : file_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open file '" + path + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text_ = buffer.str();
}

Tokenizer::Tokenizer(const std::string& name, std::string text) : file_(name), text_(std::move(text)) {}

const Token& Tokenizer::peek() {
    if (!havePeeked_) {
        peeked_ = scan();
        havePeeked_ = true;
    }
    return peeked_;
}

Token Tokenizer::next() {
    if (havePeeked_) {
        havePeeked_ = false;
        return peeked_;
    }
    return scan();
}

void Tokenizer::skipSpaceAndComments() {
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
        } else if (isSpace(c)) {
            ++pos_;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
            SourceLocation start = here();
            pos_ += 2;
            while (pos_ + 1 < text_.size() && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) {
                if (text_[pos_] == '\n') ++line_;
                ++pos_;
            }
            if (pos_ + 1 >= text_.size()) throw InputError(start, "unterminated /* comment");
            pos_ += 2;
        } else {
            return;
        }
    }
}

Token Tokenizer::scan() {
    skipSpaceAndComments();
    Token token;
    token.where = here();
    if (pos_ >= text_.size()) return token;  // Kind::End

    char c = text_[pos_];
    if (isPunctChar(c)) {
        token.kind = Token::Kind::Punct;
        token.text = std::string(1, c);
        ++pos_;
        return token;
    }
    if (c == '"') {
        token.kind = Token::Kind::String;
        ++pos_;
        while (pos_ < text_.size() && text_[pos_] != '"') {
            if (text_[pos_] == '\n') throw InputError(token.where, "unterminated string: expected '\"'");
            if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
            token.text += text_[pos_++];
        }
        if (pos_ >= text_.size()) throw InputError(token.where, "unterminated string: expected '\"'");
        ++pos_;
        return token;
    }
    token.kind = Token::Kind::Word;
    while (pos_ < text_.size()) {
        char d = text_[pos_];
        if (isSpace(d) || isPunctChar(d) || d == '"') break;
        if (d == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) break;
        token.text += d;
        ++pos_;
    }
    return token;
}

}  // namespace mps
