// The WebAssembly module's interface (clang's wasm32-wasi target, reactor model): the page
// writes a request into the buffer from gw_request_buffer(n), calls gw_handle(n), and reads
// the JSON answer of gw_answer_length() bytes at gw_answer(). web/src/gimbal_wasm.mjs wraps it.

#include <string>

#include "page.hpp"

namespace {
std::string request_buffer;
std::string answer;
}  // namespace

extern "C" {

__attribute__((export_name("gw_request_buffer"))) char* gw_request_buffer(unsigned long n) {
  request_buffer.resize(n);
  return request_buffer.data();
}

__attribute__((export_name("gw_handle"))) void gw_handle(unsigned long n) {
  answer = gimbal::web::handle_request(std::string_view(
      request_buffer.data(), n < request_buffer.size() ? n : request_buffer.size()));
}

__attribute__((export_name("gw_answer"))) const char* gw_answer() { return answer.data(); }

__attribute__((export_name("gw_answer_length"))) unsigned long gw_answer_length() {
  return answer.size();
}
}
