#include "reconsim/io/OsimFunctions.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace reconsim::osim {

namespace {

const char* const kFunctionTypes[] = {
    "Constant",           "LinearFunction",          "SimmSpline",
    "NaturalCubicSpline", "PiecewiseLinearFunction", "MultiplierFunction",
    "PolynomialFunction"};

// Types OpenSim has that cannot be expressed by our functions: recognised, so that
// the refusal names them as functions.
const char* const kUnsupportedTypes[] = {"GCVSpline",
                                         "Sine",
                                         "StepFunction",
                                         "PiecewiseConstantFunction",
                                         "LinearFunction2D",
                                         "FunctionSet",
                                         "MultivariatePolynomialFunction"};

bool one_of(const char* name, const char* const* list, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (std::strcmp(name, list[i]) == 0) return true;
  }
  return false;
}

// Knots for a function of one coordinate: its range, or [0, 1] without one.
void knot_span(double range_min, double range_max, double& x0, double& x1) {
  if (range_min < range_max && std::isfinite(range_min) && std::isfinite(range_max)) {
    x0 = range_min;
    x1 = range_max;
  } else {
    x0 = 0.0;
    x1 = 1.0;
  }
}

Function linear(double slope, double intercept, double range_min, double range_max) {
  Function f;
  if (slope == 0.0) {
    f.constant = intercept;
    return f;
  }
  double x0, x1;
  knot_span(range_min, range_max, x0, x1);
  f.curve = ScalarFunction(FunctionKind::Linear, {x0, x1},
                           {slope * x0 + intercept, slope * x1 + intercept});
  return f;
}

Function knots(Document& doc, const pugi::xml_node& node, FunctionKind kind,
               const std::string& what) {
  const std::vector<double> x = doc.child_numbers(node, "x", 0);
  const std::vector<double> y = doc.child_numbers(node, "y", 0);
  if (x.size() != y.size()) {
    doc.fail(node, what + ": <" + node.name() + "> has " + std::to_string(x.size()) +
                       " x values and " + std::to_string(y.size()) + " y values");
  }
  if (x.empty()) doc.fail(node, what + ": <" + node.name() + "> has no points");
  Function f;
  if (x.size() == 1) {  // OpenSim makes a one-point spline a constant
    f.constant = y[0];
    return f;
  }
  if (auto problem = ScalarFunction::find_problem(x, y)) {
    doc.fail(node, what + ": <" + node.name() + "> point " + std::to_string(problem->first + 1) +
                       ": " + problem->second);
  }
  f.curve = ScalarFunction(kind, x, y);
  return f;
}

}  // namespace

bool is_function_element(const pugi::xml_node& node) {
  return node.type() == pugi::node_element &&
         (one_of(node.name(), kFunctionTypes, std::size(kFunctionTypes)) ||
          one_of(node.name(), kUnsupportedTypes, std::size(kUnsupportedTypes)));
}

pugi::xml_node function_child(const pugi::xml_node& holder) {
  for (pugi::xml_node child : holder.children()) {
    if (child.type() != pugi::node_element) continue;
    if (is_function_element(child)) return child;
    if (std::strcmp(child.name(), "function") == 0) return function_child(child);
  }
  return {};
}

Function read_function(Document& doc, const pugi::xml_node& node, double range_min,
                       double range_max, const std::string& what) {
  const std::string type = node.name();
  if (type == "Constant") {
    Function f;
    f.constant = doc.child_number(node, "value", 0.0);
    return f;
  }
  if (type == "LinearFunction") {
    const std::vector<double> c = doc.child_numbers(node, "coefficients", 2);
    return linear(c[0], c[1], range_min, range_max);
  }
  if (type == "SimmSpline" || type == "NaturalCubicSpline") {
    return knots(doc, node, FunctionKind::NaturalCubicSpline, what);
  }
  if (type == "PiecewiseLinearFunction") {
    return knots(doc, node, FunctionKind::Linear, what);
  }
  if (type == "MultiplierFunction") {
    const pugi::xml_node inner = function_child(node);
    if (!inner) doc.fail(node, what + ": <MultiplierFunction> holds no function");
    Function f = read_function(doc, inner, range_min, range_max, what);
    const double scale = doc.child_number(node, "scale", 1.0);
    if (f.curve) {
      if (scale != 1.0) f.curve->scale(1.0, scale);
    } else {
      f.constant *= scale;
    }
    return f;
  }
  if (type == "PolynomialFunction") {
    // SimTK's polynomial: coefficients from the highest power down to the constant.
    std::vector<double> c = doc.child_numbers(node, "coefficients", 0);
    while (c.size() > 1 && c.front() == 0.0) c.erase(c.begin());
    if (c.empty()) return Function{};
    if (c.size() == 1) {
      Function f;
      f.constant = c[0];
      return f;
    }
    if (c.size() == 2) return linear(c[0], c[1], range_min, range_max);
    double x0, x1;
    knot_span(range_min, range_max, x0, x1);
    const int n = 41;
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
      x[i] = x0 + (x1 - x0) * i / (n - 1);
      double v = 0.0;
      for (double coefficient : c) v = v * x[i] + coefficient;
      y[i] = v;
    }
    const int degree = static_cast<int>(c.size()) - 1;
    doc.warn(node, what + ": PolynomialFunction of degree " + std::to_string(degree) +
                       " sampled into a natural cubic spline of " + std::to_string(n) +
                       " knots over [" + std::to_string(x0) + ", " + std::to_string(x1) + "]" +
                       (degree <= 3 ? " (exact inside, linear beyond)" : " (approximate)"));
    Function f;
    f.curve = ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
    return f;
  }
  if (one_of(node.name(), kUnsupportedTypes, std::size(kUnsupportedTypes))) {
    doc.fail(node, what + ": function type <" + type +
                       "> cannot be expressed by a ReconSim function (constant, linear, natural "
                       "cubic spline)");
  }
  doc.fail(node, what + ": <" + type + "> is not a function type ReconSim knows");
}

}  // namespace reconsim::osim
