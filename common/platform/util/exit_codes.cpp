#include "platform/util/exit_codes.h"

#include <iostream>
#include <stdexcept>

#include "platform/util/input_error.h"

namespace naoloop::util {

int exit_code_of(const std::exception_ptr& error) {
  if (!error) return kExitOk;
  try {
    std::rethrow_exception(error);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? kExitOk : kExitBadInput;
  } catch (const InputError&) {
    return kExitBadInput;
  } catch (const std::invalid_argument&) {
    return kExitBadInput;
  } catch (...) {
    return kExitFailed;
  }
}

int report_error(const std::string& program, const std::exception_ptr& error) {
  if (!error) return kExitOk;
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
  } catch (...) {
    std::cerr << program << ": unknown error\n";
  }
  return exit_code_of(error);
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  app.exit(error);  // prints the help, the version or the error
  return exit_code_of(std::make_exception_ptr(error));
}

}  // namespace naoloop::util
