#include "protocol.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <iostream>
#include <ostream>
#include <sstream>

namespace transforms::check {
namespace {

// Splits on spaces and tabs.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// One number of a line: strtod (which reads nan and inf as the protocol
// writes them); nullopt if the word is not a whole number. strtod stops at a
// NUL byte, so the end is compared with the word's length, not with '\0'
// ("1\0junk" is not 1).
std::optional<double> number(std::string_view word) {
  const std::string text(word);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

// "call <name> <count>" -> (name, count), else nullopt.
std::optional<std::pair<std::string, int>> parse_call(std::string_view line) {
  const auto w = words(line);
  if (w.size() != 3 || w[0] != "call") return std::nullopt;
  int count = -1;
  const auto [ptr, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
  if (ec != std::errc{} || ptr != w[2].data() + w[2].size() || count < 0) return std::nullopt;
  return std::pair{std::string(w[1]), count};
}

}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

int serve(std::istream& in, std::ostream& out, const std::vector<std::string>& provided,
          const SampleFunction& compute) {
  std::string line;
  if (!std::getline(in, line) || line != kProtocolHello) {
    std::cerr << "expected the hello line \"" << kProtocolHello << "\"\n";
    return 3;
  }
  out << "provides";
  for (const std::string& name : provided) out << ' ' << name;
  out << '\n' << std::flush;
  while (std::getline(in, line)) {
    if (line == "quit") return 0;
    const auto request = parse_call(line);
    if (!request) {
      std::cerr << "malformed request line: " << line << "\n";
      return 3;
    }
    const auto& [name, count] = *request;
    const FunctionSpec* f = find_function(name);
    std::vector<std::vector<double>> samples(static_cast<std::size_t>(count));
    bool ok = true;
    for (auto& sample : samples) {
      if (!std::getline(in, line)) return 3;
      for (const auto word : words(line)) {
        const auto value = number(word);
        if (!value) ok = false;
        sample.push_back(value.value_or(0.0));
      }
      if (f != nullptr && static_cast<int>(sample.size()) != f->input_size()) ok = false;
    }
    const bool is_provided = std::find(provided.begin(), provided.end(), name) != provided.end();
    if (f == nullptr || !is_provided || !ok) {
      out << "error "
          << (f == nullptr   ? "unknown function "
              : !is_provided ? "not provided: "
                             : "bad input to ")
          << name << '\n'
          << std::flush;
      continue;
    }
    std::ostringstream reply;
    reply << "ok " << count << '\n';
    std::vector<double> result(static_cast<std::size_t>(f->output_size()));
    for (const auto& sample : samples) {
      std::fill(result.begin(), result.end(), 0.0);
      compute(*f, sample.data(), result.data());
      for (std::size_t i = 0; i < result.size(); ++i)
        reply << (i ? " " : "") << format_number(result[i]);
      reply << '\n';
    }
    out << reply.str() << std::flush;
  }
  return 0;
}

std::string encode_request(const FunctionSpec& f, const std::vector<double>& inputs, int count) {
  std::string text = "call " + std::string(f.name) + " " + std::to_string(count) + "\n";
  const int width = f.input_size();
  for (int s = 0; s < count; ++s) {
    for (int i = 0; i < width; ++i) {
      if (i) text += ' ';
      text += format_number(inputs[static_cast<std::size_t>(s * width + i)]);
    }
    text += '\n';
  }
  return text;
}

bool ReplyScanner::operator()(std::string_view text) {
  for (; scanned_ < text.size(); ++scanned_) {
    if (text[scanned_] != '\n') continue;
    if (++lines_ == 1) {
      // An error (or garbage) is one line; "ok <n>" is followed by n lines.
      needs_body_ = count_ > 0 && text.starts_with("ok ");
      if (!needs_body_) return true;
    } else if (lines_ == static_cast<std::size_t>(count_) + 1) {
      ++scanned_;
      return true;
    }
  }
  return lines_ >= 1 && (!needs_body_ || lines_ >= static_cast<std::size_t>(count_) + 1);
}

Reply parse_reply(const FunctionSpec& f, std::string_view text, int count) {
  Reply reply;
  const std::size_t first = text.find('\n');
  const std::string_view head = text.substr(0, first);
  const auto extra = [&](std::size_t end) {
    reply.kind = Reply::Kind::kMalformed;
    reply.message = std::to_string(text.size() - end) +
                    " bytes after the answer's last line (\"" +
                    printable(text.substr(end, 40)) + "\")";
    return reply;
  };
  if (head.starts_with("error")) {
    if (first != std::string_view::npos && first + 1 < text.size()) return extra(first + 1);
    reply.kind = Reply::Kind::kError;
    reply.message = printable(head.substr(std::min<std::size_t>(6, head.size())));
    return reply;
  }
  const auto w = words(head);
  if (w.size() != 2 || w[0] != "ok" || w[1] != std::to_string(count)) {
    reply.message = "the reply's first line is \"" + printable(head.substr(0, 80)) +
                    "\", expected \"ok " + std::to_string(count) + "\"";
    return reply;
  }
  std::size_t position = first + 1;
  const int width = f.output_size();
  for (int s = 0; s < count; ++s) {
    const std::size_t end = text.find('\n', position);
    const std::string_view line = text.substr(position, end - position);
    position = end + 1;
    const auto numbers = words(line);
    if (static_cast<int>(numbers.size()) != width) {
      reply.message = "sample " + std::to_string(s) + ": " + std::to_string(numbers.size()) +
                      " numbers, expected " + std::to_string(width);
      return reply;
    }
    for (const auto word : numbers) {
      const auto value = number(word);
      if (!value) {
        reply.message = "sample " + std::to_string(s) + ": \"" + printable(word.substr(0, 40)) +
                        "\" is not a number";
        return reply;
      }
      reply.values.push_back(*value);
    }
  }
  if (position < text.size()) return extra(position);
  reply.kind = Reply::Kind::kOk;
  return reply;
}

std::string printable(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  const auto escape = [&out](unsigned char c) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 15];
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (c == '\n' && keep_newlines) {
      out += '\n';
      ++i;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, continuation bytes
    // 10xxxxxx, no overlong form, no surrogate, at most U+10FFFF, no C1 control.
    const std::size_t length = c >= 0xc2 && c <= 0xdf   ? 2
                               : c >= 0xe0 && c <= 0xef ? 3
                               : c >= 0xf0 && c <= 0xf4 ? 4
                                                        : 0;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (valid) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      if ((c == 0xe0 && c1 < 0xa0) || (c == 0xed && c1 >= 0xa0) || (c == 0xf0 && c1 < 0x90) ||
          (c == 0xf4 && c1 >= 0x90) || (c == 0xc2 && c1 < 0xa0))
        valid = false;
    }
    if (!valid) {
      escape(c);
      ++i;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::optional<std::vector<std::string>> parse_provides(std::string_view line) {
  const auto w = words(line);
  if (w.empty() || w[0] != "provides") return std::nullopt;
  std::vector<std::string> names;
  for (std::size_t i = 1; i < w.size(); ++i) names.emplace_back(w[i]);
  return names;
}

}  // namespace transforms::check
