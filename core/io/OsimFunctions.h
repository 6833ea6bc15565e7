// OpenSim's functions of one coordinate (Constant, LinearFunction, SimmSpline,
// NaturalCubicSpline, PiecewiseLinearFunction, MultiplierFunction,
// PolynomialFunction) as a constant or one of our ScalarFunctions. Internal to the
// .osim reader.
//
// Each maps exactly:
//   * SimmSpline and OpenSim's NaturalCubicSpline are both Forsythe, Malcolm & Moler's
//     spline (end third derivatives from divided differences, linear beyond the end
//     knots; OpenSim/Common/NaturalCubicSpline.cpp computes its coefficients with the
//     same code as SimmSpline), which is our NaturalCubicSpline;
//   * PiecewiseLinearFunction extrapolates with its end slopes, as our Linear does;
//   * LinearFunction(slope, intercept) is a Linear through two knots (at the ends of
//     the coordinate's range, so the joint editor shows them where they matter):
//     exact everywhere, since Linear extrapolates linearly;
//   * MultiplierFunction(f, scale) is f with its y values scaled;
//   * PolynomialFunction of degree 0 or 1 is a constant or a Linear. Higher degrees
//     are sampled over the coordinate's range into a natural cubic spline (exact
//     within the range for degree <= 3, since the spline reproduces cubics) with a
//     warning.
// Anything else (GCVSpline, Sine, StepFunction, ...) is refused with its line.
#pragma once

#include <optional>
#include <pugixml.hpp>

#include "reconsim/io/OsimXml.h"
#include "reconsim/model/ScalarFunction.h"

namespace reconsim::osim {

struct Function {
  // A function that does not vary is a constant (Constant, a zero slope, ...).
  std::optional<ScalarFunction> curve;
  double constant = 0.0;

  bool is_constant() const { return !curve.has_value(); }
  double value(double x) const { return curve ? curve->value(x) : constant; }
};

// Whether an element names one of the function types above.
bool is_function_element(const pugi::xml_node& node);

// Reads the function element `node` (e.g. <SimmSpline>). `range_min` and `range_max`
// are the range of the coordinate it is a function of (used to place knots; pass
// min >= max when there is none). `what` names the function's role in messages
// ("joint knee_r, translation1").
Function read_function(Document& doc, const pugi::xml_node& node, double range_min,
                       double range_max, const std::string& what);

// The function element held by `holder`: 3.x writes <function><SimmSpline>...,
// 4.x writes the function itself (<SimmSpline name="function">), and muscle
// curves are <active_force_length_curve><SimmSpline>... Null when there is none.
pugi::xml_node function_child(const pugi::xml_node& holder);

}  // namespace reconsim::osim
