#include <cstdio>
#include <iostream>

#include "cli/Commands.h"
#include "cli/ModelArguments.h"
#include "cli/RenamedOptions.h"
#include "reconsim/io/Csv.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/script/CoordinateDirection.h"

namespace reconsim {

namespace {

std::string quantity_names() {
  std::string names;
  for (Quantity q : all_quantities())
    names += (names.empty() ? "" : ", ") + std::string(to_string(q));
  return names;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "sweep", "A quantity of muscles or a group over one coordinate's range, the others held");
  struct Options {
    ModelOptions model;
    std::string coordinate, quantity = "moment", muscles, group;
    std::string moment_coordinate;
    double from = 0, to = 0, step = 1;
    bool sum = false, csv = false;
  };
  auto o = std::make_shared<Options>();
  ModelOptionsHelp help;
  help.pose = "the other coordinates, e.g. knee_angle=-90";
  add_model_options(command, o->model, help);
  auto* coordinate = command->add_option("--coordinate", o->coordinate, "the coordinate to sweep");
  auto* renamed_coordinate = add_renamed_option(command, "--coord", "--coordinate", o->coordinate);
  command->add_option("--from", o->from, "start (degrees, or metres for a translation)")
      ->required();
  command->add_option("--to", o->to, "end (degrees, or metres)")->required();
  command->add_option("--step", o->step, "step (degrees, or metres)")->required();
  command->add_option("--quantity", o->quantity, "one of: " + quantity_names());
  auto* muscles = command->add_option("--muscles", o->muscles, "muscle names, comma-separated");
  auto* group = command->add_option("--group", o->group, "a muscle group (its members)");
  muscles->excludes(group);
  command->add_option("--moment-coordinate", o->moment_coordinate,
                      "the coordinate of moment arms and moments (default: --coordinate)");
  add_renamed_option(command, "--moment-coord", "--moment-coordinate", o->moment_coordinate);
  command->add_flag("--sum", o->sum,
                    "one summed curve; for a group's moment, only the members whose moment has "
                    "the group's direction (e.g. extension for hip_ext)");
  command->add_flag("--csv", o->csv, "CSV (the default output is a plain table)");
  command->callback([o, coordinate, renamed_coordinate, &status] {
    try {
      reject_both(coordinate, renamed_coordinate);
      const LoadedModel loaded = load_model(o->model);
      const Model& model = loaded.model;
      if (o->coordinate.empty()) throw std::invalid_argument("sweep: needs --coordinate NAME");
      SweepRequest request;
      request.coordinate = require_coordinate(model, o->coordinate);
      const Coordinate& swept = model.coordinates[request.coordinate];
      request.from = coordinate_from_user(swept, o->from);
      request.to = coordinate_from_user(swept, o->to);
      request.step = coordinate_from_user(swept, o->step);
      require_increasing_range(model, request.coordinate, request.from, request.to, "sweep");
      const auto quantity = parse_quantity(o->quantity);
      if (!quantity) {
        throw std::invalid_argument("unknown quantity '" + o->quantity + "'; use one of " +
                                    quantity_names());
      }
      request.quantity = *quantity;
      if (!o->moment_coordinate.empty()) {
        request.moment_coordinate = require_coordinate(model, o->moment_coordinate);
      }
      if (!o->group.empty()) {
        request.muscles = model.groups[require_group(model, o->group)].muscles;
        int coordinate = -1, sign = 0;
        if (o->sum && group_direction(model, o->group, coordinate, sign)) {
          request.direction = sign;
          if (o->moment_coordinate.empty()) request.moment_coordinate = coordinate;
        }
      } else if (!o->muscles.empty()) {
        request.muscles = parse_muscle_list(model, o->muscles);
      } else {
        throw std::invalid_argument("name the muscles with --muscles or --group");
      }
      request.sum = o->sum;
      const State pose = posed_state(model, o->model);
      const SweepResult result = sweep(model, pose, request);

      const char* separator = o->csv ? "," : "\t";
      // CSV headers are quoted as RFC 4180 says (a name may hold a comma); the plain
      // table is for reading.
      auto header = [&](const std::string& text) { return o->csv ? csv_field(text) : text; };
      std::cout << header(swept.name + " (" + coordinate_unit(swept) + ")");
      // A ratio has no unit (""), as in plots and rs.motion: its header has none.
      const std::string unit_name = quantity_unit(request.quantity);
      const std::string unit = unit_name.empty() ? "" : " (" + unit_name + ")";
      if (request.sum) {
        std::cout << separator
                  << header((o->group.empty() ? "sum" : o->group) + " " + o->quantity + unit);
      } else {
        for (int m : request.muscles) {
          std::cout << separator << header(model.muscles[m].name + unit);
        }
      }
      std::cout << "\n";
      for (std::size_t i = 0; i < result.x.size(); ++i) {
        // 12 digits: the sample points are exact in radians, not in degrees.
        char x[32];
        std::snprintf(x, sizeof x, "%.12g", coordinate_to_user(swept, result.x[i]));
        std::cout << x;
        for (const auto& curve : result.curves) std::cout << separator << format_number(curve[i]);
        std::cout << "\n";
      }
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
