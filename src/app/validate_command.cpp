// `hopperflow validate`: the contact-law validation suite (src/validate/),
// measured vs exact, one row per case and quantity; exit 1 on any failure.
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "app/commands.hpp"
#include "validate/validation_case.hpp"

namespace po = boost::program_options;

namespace {

void print_csv(const std::vector<hf::validate::ValidationRow>& rows) {
  std::printf("case,quantity,measured,exact,rel_error,tolerance,pass\n");
  for (const auto& r : rows)
    std::printf("%s,%s,%.17g,%.17g,%.6e,%.6e,%s\n", r.case_name.c_str(), r.quantity.c_str(), r.measured, r.exact,
                r.rel_error, r.tolerance, r.pass ? "true" : "false");
}

void print_table(const std::vector<hf::validate::ValidationRow>& rows) {
  std::printf("%-28s %-26s %16s %16s %10s %10s %s\n", "case", "quantity", "measured", "exact", "rel_error",
              "tolerance", "pass");
  for (const auto& r : rows)
    std::printf("%-28s %-26s %16.9g %16.9g %10.2e %10.2e %s\n", r.case_name.c_str(), r.quantity.c_str(), r.measured,
                r.exact, r.rel_error, r.tolerance, r.pass ? "yes" : "FAIL");
}

}  // namespace

int hf::app::validate_main(int argc, char** argv) {
  std::string format = "table", selector;
  bool list = false;
  po::options_description opts(
      "usage: hopperflow validate [options]\n"
      "Runs the analytic contact-law benchmarks through the engine and prints, per case and\n"
      "quantity, measured, exact, relative error, tolerance and pass; exits 1 if any fails.\n"
      "Options");
  opts.add_options()("help,h", "print this help and exit")(
      "format", po::value<std::string>(&format)->default_value("table"),
      "output format: table (aligned, for reading) or csv (columns "
      "case,quantity,measured,exact,rel_error,tolerance,pass)")(
      "case", po::value<std::string>(&selector)->default_value(""),
      "run only the case with this name, or every case of this family (head_on, wall_normal, oblique, "
      "resting, inclined, elastic_gas, momentum, determinism); empty: all")(
      "list", po::bool_switch(&list)->default_value(false), "list the case names and families, run nothing");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow validate: " << e.what() << "\n\n" << opts << '\n';
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts << '\n';
    return 0;
  }
  if (format != "table" && format != "csv") {
    std::cerr << "hopperflow validate: --format = '" << format << "': accepted values are table, csv\n";
    return 2;
  }
  const auto cases = hf::validate::select_cases(selector);
  if (list) {
    for (const auto& c : hf::validate::all_validation_cases()) std::cout << c.name << "  (" << c.family << ")\n";
    return 0;
  }
  if (cases.empty()) {
    std::cerr << "hopperflow validate: --case = '" << selector
              << "': no case or family of that name (hopperflow validate --list shows them)\n";
    return 2;
  }
  std::vector<hf::validate::ValidationRow> rows;
  for (const auto& c : cases) {
    // A case that cannot run (the engine refused its set-up) is a failed row, not the end of the suite.
    try {
      for (auto& r : c.run(hf::validate::Effort::Full)) rows.push_back(std::move(r));
    } catch (const std::exception& e) {
      std::cerr << "hopperflow validate: case " << c.name << " could not run: " << e.what() << '\n';
      const double nan = std::numeric_limits<double>::quiet_NaN();
      rows.push_back({c.name, "could_not_run", nan, nan, nan, nan, false});
    }
  }
  if (format == "csv")
    print_csv(rows);
  else
    print_table(rows);
  std::size_t failed = 0;
  for (const auto& r : rows) failed += !r.pass;
  if (format == "table")
    std::printf("\n%zu rows, %zu failed\n", rows.size(), failed);
  return failed == 0 ? 0 : 1;
}
