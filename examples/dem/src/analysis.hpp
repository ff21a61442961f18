// Reference DEM: the paper's macro- and micro-metrics from a time series (docs/physics.md section 9).
#pragma once

#include <vector>

namespace dem {

/// Structural yield: the point of largest gradient of a curve y(p') (paper section 4.1.1).
struct YieldPoint {
  bool found;
  double stress;    ///< p' at the largest gradient (Pa)
  double gradient;  ///< |dy/dp'| (1/Pa) or |dy/d ln p'| (-) there
};

/// Against p' itself (the paper's e-p curve) or against ln p' (the semi-log compression plot).
enum class StressAxis { linear, log };

/// The largest gradient of y(p') (sign = -1 for e, which falls; +1 for the breakage ratio).
/// y is averaged in bins of `bin` in ln p' (empty bins interpolated), smoothed by a centred moving
/// average over 2 half_window + 1 bins and differenced centrally (divided by p' on the linear axis);
/// the maximum is refined by a least-squares parabola over +-half_window bins around it (the knee of a
/// bonded sample is broad: the argmax alone would follow the noise). Points with p' < p_min are ignored.
/// Not found when the maximum lies at either end of the range (no knee in it), except at the upper end
/// when `peaked`: the curve ends where p' reached its maximum and turned back (a sample failing in
/// shear), and its steepest point is that maximum.
YieldPoint structural_yield(const std::vector<double>& p, const std::vector<double>& y, double sign, double p_min,
                            StressAxis axis = StressAxis::linear, bool peaked = false, double bin = 0.025,
                            int half_window = 4);

/// Deviatoric response of a shear test.
struct Strength {
  double peak;           ///< max q (Pa)
  double peak_strain;    ///< axial strain at the peak (-)
  double residual;       ///< mean q over the last 10 % of the axial-strain range (Pa)
  double secant_modulus; ///< E50 = (q_peak / 2) / axial strain where q first reaches q_peak / 2 (Pa)
};

/// q(eps_a) of the shear stage, measured from its first point.
Strength shear_strength(const std::vector<double>& axial_strain, const std::vector<double>& q);

}  // namespace dem
