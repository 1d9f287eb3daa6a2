// Ceres fits of the Chapter 3 correlations to what the thesis states in words: the thickness
// correlation 3-5 (yields, roughness, cut-off times), Arrhenius laws for the dry-out time and the
// viscosity growth rate (3.3.2, 3-4), and synthetic round trips that test the standard errors.
#include <cmath>

#include "coker/gaussian_noise.hpp"
#include "coker/temperature_model.hpp"
#include "coker/thickness_fit.hpp"
#include "coker_support.hpp"

namespace {
using namespace wp::validation;
using namespace wp::validation::coker_scenes;
using wp::core::Tolerance;
namespace ck = wp::coker;

constexpr std::uint64_t seed = 20100122;  // fixed: the round trips are bitwise reproducible

ck::ThicknessConstraints read_constraints(const Table& t) {
  const ck::ThicknessConstraints ref = ck::thesis::thickness_constraints();  // for the stated sigmas
  ck::ThicknessConstraints c;
  const auto& kind = t.column("kind").values;
  const auto& h0 = t.column("h0 (um)").values;
  const auto& v = t.column("value").values;
  const auto& time = t.column("time (-)").values;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (kind[i] == 1) c.yields.push_back({h0[i] * 1e-6, v[i], ref.yields.front().sigma});
    if (kind[i] == 2) c.roughness.push_back({h0[i] * 1e-6, v[i] * 1e-6, 6.5e-6, ref.roughness.front().sigma});
    if (kind[i] == 3)
      c.cutoffs.push_back({h0[i] * 1e-6, v[i] * 1e-6, time[i] + 0.5 * thesis_step, ref.cutoffs.front().sigma});
  }
  return c;
}

std::string param_table(const ck::FitReport& r, const std::vector<double>& reference, const std::string& ref_name) {
  std::string s =
      "| parameter | fit | std error | " + ref_name + " | (" + ref_name + " - fit) / SE |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.names.size(); ++i)
    s += fmt::format("| {} | {:.6g} | {:.3g} | {:.6g} | {:+.2f} |\n", r.names[i], r.values[static_cast<long>(i)],
                     r.std_errors[static_cast<long>(i)], reference[i],
                     (reference[i] - r.values[static_cast<long>(i)]) / r.std_errors[static_cast<long>(i)]);
  return s;
}

std::string residual_text(const std::vector<double>& res) {
  std::string s;
  for (double x : res) s += fmt::format("{:+.2f} ", x);
  return s;
}

// Fit (a): 3-5 against the stated constraints.
ck::ThicknessFit thickness_fit(SceneContext& ctx) {
  const ck::ThicknessConstraints c = read_constraints(read_csv(ctx.data_dir() / "thickness_constraints.csv"));
  const ck::ThicknessCoefficients th = ck::thesis::thickness_3_5();
  const ck::ThicknessFit fit = ck::fit_thickness(c, th);
  const auto& r = fit.report;
  ctx.check_true("thickness fit converged", "usable Ceres solution", r.converged, r.converged, "Ceres summary");
  std::vector<double> thesis_res;
  double thesis_chi2 = 0.0;
  const std::vector<double> model = ck::constraint_values(th, c);
  std::size_t i = 0;
  for (const auto& d : c.yields) thesis_res.push_back((model[i++] - d.yield) / d.sigma);
  for (const auto& d : c.roughness) thesis_res.push_back((model[i++] - d.roughness) / d.sigma);
  for (const auto& d : c.cutoffs) thesis_res.push_back((model[i++] - d.time) / d.sigma);
  for (double x : thesis_res) thesis_chi2 += x * x;
  constexpr double chi2_3_95 = 7.8147;  // 95 % quantile of chi-square with 3 degrees of freedom
  ctx.check_true("thesis coefficients inside the fit's 95 % joint confidence region",
                 fmt::format("chi2(thesis) - chi2(fit) <= {:g}", chi2_3_95),
                 fmt::format("{:.2f}", thesis_chi2 - r.chi2), thesis_chi2 - r.chi2 <= chi2_3_95,
                 "likelihood-ratio region for 3 parameters with the stated (rounding) sigmas: the thesis's hand-made "
                 "coefficients should be compatible with its own stated constraints");
  ctx.we_got(
      "Fit (a), 3-5 against 3 yields, 3 roughness values and 3 cut-off times (sigmas: uniform rounding of the "
      "printed digit, 1/sqrt(12) of a unit; l = 0):\n\n" +
      param_table(r, {th.exponent, th.coefficient, th.time_exponent}, "thesis") +
      fmt::format("\nchi2 = {:.2f} for {} degrees of freedom (thesis coefficients: chi2 = {:.2f}). Weighted "
                  "residuals (yields 10/20/30, roughness 15/20/30, cut-offs 15/20/30): fit {}; thesis {}.",
                  r.chi2, r.dof, thesis_chi2, residual_text(r.residuals), residual_text(thesis_res)));
  return fit;
}

void thickness_curves(SceneContext& ctx, const ck::ThicknessFit& fit) {
  const ck::ThicknessCorrelation th(ck::thesis::thickness_3_5()), fitted(fit.coefficients);
  Figure fig{"thickness_fit.png",
             "3-5: thesis coefficients and the Ceres fit",
             "normalized reaction time t (-)",
             "h (um)",
             false,
             false,
             {}};
  for (double h0 : {10.0, 20.0, 30.0}) {
    std::vector<double> t, a, b;
    for (int i = 0; i <= 1000; ++i) {
      t.push_back(i * 1e-3);
      a.push_back(th.thickness(h0 * 1e-6, t.back()).thickness * 1e6);
      b.push_back(fitted.thickness(h0 * 1e-6, t.back()).thickness * 1e6);
    }
    const std::string f = "thickness_fit_" + um_label(h0) + ".csv";
    ctx.write_csv(f, {{"t (-)", t}, {"h thesis (um)", a}, {"h fit (um)", b}});
    fig.series.push_back({"thesis, h0 = " + um_label(h0), f, "t (-)", "h thesis (um)"});
    fig.series.push_back({"fit, h0 = " + um_label(h0), f, "t (-)", "h fit (um)", "dashed"});
  }
  ctx.figure(fig);
}

// What the fitted coefficients do to the critical-velocity peaks (the peaks were not fitted).
void peak_comparison(SceneContext& ctx, const ck::ThicknessFit& fit) {
  std::vector<double> temps, films, u_th, u_fit, t_th, t_fit;
  std::string text =
      "| T (C) | h0 (um) | peak u* thesis (m/s) | peak u* fit (m/s) | change | peak t thesis | peak t fit "
      "|\n|---|---|---|---|---|---|---|\n";
  bool same_times = true;
  for (double T : ck::thesis::reaction_temperatures_c)
    for (std::size_t i = 0; i < films_um.size(); ++i) {
      ck::CokerParams p = ck::thesis::table_3_2(T, films_um[i] * 1e-6);
      p.roughness = ck::thesis::printed_roughness(p.film);
      const auto a = ck::CokerModel(p).grid_summary(thesis_step);
      p.thickness = fit.coefficients;
      const auto b = ck::CokerModel(p).grid_summary(thesis_step);
      temps.push_back(T), films.push_back(films_um[i]), u_th.push_back(a.peak_velocity),
          u_fit.push_back(b.peak_velocity);
      t_th.push_back(a.peak_time), t_fit.push_back(b.peak_time);
      same_times = same_times && std::abs(b.peak_time - peak_times[i]) < 1e-9;
      text +=
          fmt::format("| {:g} | {:g} | {:.4f} | {:.4f} | {:+.1f} % | {:g} | {:g} |\n", T, films_um[i], a.peak_velocity,
                      b.peak_velocity, 100 * (b.peak_velocity / a.peak_velocity - 1), a.peak_time, b.peak_time);
    }
  ctx.write_csv("peaks_thesis_vs_fit.csv", {{"T (C)", temps},
                                            {"h0 (um)", films},
                                            {"peak u thesis (m/s)", u_th},
                                            {"peak u fit (m/s)", u_fit},
                                            {"peak t thesis (-)", t_th},
                                            {"peak t fit (-)", t_fit}});
  ctx.we_got("Critical-velocity peaks (grid 0.01, printed roughness) with the thesis and the fitted 3-5:\n\n" + text);
  ctx.check_true("fitted 3-5 gives the stated peak times 0.01, 0.03, 0.07 on the grid", "0.01, 0.03, 0.07 at every T",
                 same_times ? "yes" : "no", same_times,
                 "the peak times were not fitted: an independent test of the fitted correlation (3.4.1, bullet 3)");
}

// Fit (b): Arrhenius laws for the dry-out rate and the viscosity growth rate in real time.
void arrhenius_fits(SceneContext& ctx) {
  const Table t = read_csv(ctx.data_dir() / "arrhenius_inputs.csv");
  ck::ArrheniusData d;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double tdry = t.column("dry-out time (s)").values[i];
    d.temperature_k.push_back(ck::celsius_to_kelvin(t.column("T (C)").values[i]));
    d.dry_out_rate.push_back(1.0 / tdry);
    d.viscosity_rate.push_back(t.column("viscosity slope (mPa.s)").values[i] * 1e-3 / tdry);
  }
  const ck::ArrheniusData embedded = ck::thesis::arrhenius_data();
  ctx.check_true("data file equals the library's thesis constants", "identical",
                 d.dry_out_rate == embedded.dry_out_rate && d.viscosity_rate == embedded.viscosity_rate ? "identical"
                                                                                                        : "different",
                 d.dry_out_rate == embedded.dry_out_rate && d.viscosity_rate == embedded.viscosity_rate,
                 "the CLI uses the constants compiled into the library");
  const ck::ArrheniusFit dry = ck::fit_dry_out_rate(d), visc = ck::fit_viscosity_rate(d);
  constexpr std::array<double, 3> half_unit{5.0, 0.5, 0.05};  // 240 (read as 2 s.f.), 24, 14.4
  constexpr std::array<const char*, 3> printed{"240 (2 s.f.)", "24", "14.4"};
  std::vector<double> T, t_data, t_fit, r_data, r_fit;
  for (std::size_t i = 0; i < d.temperature_k.size(); ++i) {
    const double tf = 1.0 / dry.law(d.temperature_k[i]), td = 1.0 / d.dry_out_rate[i];
    ctx.check_close(fmt::format("Arrhenius dry-out time at {:g} C (s)", t.column("T (C)").values[i]), td, tf,
                    Tolerance{half_unit[i], 0}, std::string("half a unit of the last printed digit of ") + printed[i]);
  }
  for (double tc = 400.0; tc <= 530.0 + 1e-9; tc += 2.0) {
    T.push_back(tc);
    t_fit.push_back(1.0 / dry.law(ck::celsius_to_kelvin(tc)));
    r_fit.push_back(visc.law(ck::celsius_to_kelvin(tc)));
  }
  std::vector<double> Td;
  for (std::size_t i = 0; i < d.temperature_k.size(); ++i)
    Td.push_back(t.column("T (C)").values[i]), t_data.push_back(1.0 / d.dry_out_rate[i]),
        r_data.push_back(d.viscosity_rate[i]);
  ctx.write_csv("arrhenius_fit.csv",
                {{"T (C)", T}, {"dry-out time fit (s)", t_fit}, {"viscosity rate fit (Pa s/s)", r_fit}});
  ctx.write_csv("arrhenius_data.csv",
                {{"T (C)", Td}, {"dry-out time (s)", t_data}, {"viscosity rate (Pa s/s)", r_data}});
  ctx.figure({"arrhenius_dry_out.png",
              "Dry-out time: thesis values and Arrhenius fit",
              "T (C)",
              "dry-out time (s)",
              false,
              true,
              {{"Arrhenius fit", "arrhenius_fit.csv", "T (C)", "dry-out time fit (s)"},
               {"thesis (3.3.2)", "arrhenius_data.csv", "T (C)", "dry-out time (s)", "points"}}});
  ctx.figure({"arrhenius_viscosity_rate.png",
              "Viscosity growth rate in real time: 3-4 / t_dry and Arrhenius fit",
              "T (C)",
              "d mu / d(reaction time) (Pa s / s)",
              false,
              true,
              {{"Arrhenius fit", "arrhenius_fit.csv", "T (C)", "viscosity rate fit (Pa s/s)"},
               {"3-4 slope / dry-out time", "arrhenius_data.csv", "T (C)", "viscosity rate (Pa s/s)", "points"}}});
  const auto law_text = [](const char* name, const ck::ArrheniusFit& f) {
    const auto& r = f.report;
    return fmt::format(
        "{}: ln y(T_ref = {:.2f} K) = {:.5f} +- {:.2g}, T_a = {:.0f} +- {:.0f} K (E_a = {:.1f} +- {:.1f} "
        "kJ/mol), A = {:.4g}; residuals in ln y {}(sigma unknown: covariance scaled by chi2/dof, "
        "1 degree of freedom).",
        name, f.law.reference_temperature, r.values[0], r.std_errors[0], r.values[1], r.std_errors[1],
        r.values[1] * 8.314462618e-3, r.std_errors[1] * 8.314462618e-3, f.law.prefactor(), residual_text(r.residuals));
  };
  ctx.we_got("Fit (b): " + law_text("dry-out rate 1/t_dry (1/s)", dry) + " " +
             law_text("viscosity growth rate s/t_dry (Pa s/s)", visc));
  ctx.we_got(fmt::format(
      "The dry-out times are Arrhenius to 0.3 %. The viscosity growth rates (110.6, 1255, 1459 mPa.s/s) "
      "are not: the local activation temperature is {:.0f} K between 400 and 503 C but {:.0f} K "
      "between 503 and 530 C, so one Arrhenius law misses 3-4 by up to {:.0f} % at the nodes and "
      "the map between the nodes jumps there (see coker-temperature-map).",
      std::log(d.viscosity_rate[1] / d.viscosity_rate[0]) / (1 / d.temperature_k[0] - 1 / d.temperature_k[1]),
      std::log(d.viscosity_rate[2] / d.viscosity_rate[1]) / (1 / d.temperature_k[1] - 1 / d.temperature_k[2]),
      100 * std::abs(std::expm1(visc.report.residuals[1]))));
}

// Fit (c): synthetic data from known coefficients plus N(0, sigma) noise, fitted back.
void round_trips(SceneContext& ctx) {
  const ck::ThicknessConstraints c = ck::thesis::thickness_constraints();
  const ck::ThicknessCoefficients truth = ck::thesis::thickness_3_5();
  const std::vector<double> clean = ck::constraint_values(truth, c);
  std::vector<double> sig;
  for (const auto& d : c.yields) sig.push_back(d.sigma);
  for (const auto& d : c.roughness) sig.push_back(d.sigma);
  for (const auto& d : c.cutoffs) sig.push_back(d.sigma);
  ck::GaussianNoise noise(seed);
  const int replicas = ctx.full() ? 1000 : 200;
  int within1 = 0, total = 0;
  const double true_x[3] = {truth.exponent, truth.coefficient, truth.time_exponent};
  for (int rep = 0; rep < replicas; ++rep) {
    std::vector<double> v = clean;
    for (std::size_t i = 0; i < v.size(); ++i) v[i] += sig[i] * noise.next();
    const ck::ThicknessFit f = ck::fit_thickness(ck::with_values(c, v), truth);
    for (long k = 0; k < 3; ++k, ++total) within1 += std::abs(f.report.values[k] - true_x[k]) <= f.report.std_errors[k];
    if (rep == 0) {
      bool in3 = true;
      for (long k = 0; k < 3; ++k) in3 = in3 && std::abs(f.report.values[k] - true_x[k]) <= 3 * f.report.std_errors[k];
      ctx.check_true("round trip (first replica): thickness coefficients recovered within 3 SE",
                     "abs(fit - truth) <= 3 SE for p, c, q", in3 ? "yes" : "no", in3,
                     "3 standard errors: 99.7 % of a Gaussian estimate; seed fixed");
      ctx.we_got("Fit (c), first synthetic replica of the thickness constraints:\n\n" +
                 param_table(f.report, {true_x[0], true_x[1], true_x[2]}, "truth"));
    }
  }
  const double frac = static_cast<double>(within1) / total, expected = 0.6827;
  ctx.check_close("round trip: fraction of estimates within 1 SE of the truth", expected, frac,
                  Tolerance{3.0 * std::sqrt(expected * (1 - expected) / total), 0},
                  fmt::format("3 binomial standard deviations for {} estimates: tests that the Ceres standard errors "
                              "are the right size, not only that the fit lands near the truth",
                              total));
  // Arrhenius: 14 temperatures, known sigma in ln y.
  const ck::ArrheniusLaw law = ck::fit_dry_out_rate(ck::thesis::arrhenius_data()).law;
  std::vector<double> T, y;
  constexpr double log_sigma = 0.03;
  for (double tc = 400.0; tc <= 530.0 + 1e-9; tc += 10.0) {
    T.push_back(ck::celsius_to_kelvin(tc));
    y.push_back(law(T.back()) * std::exp(log_sigma * noise.next()));
  }
  const ck::ArrheniusFit f = ck::fit_arrhenius(T, y, log_sigma);
  const double tx[2] = {law.log_value_at_reference, law.activation_temperature};
  // The synthetic data have a slightly different T_ref; compare the law at that T_ref.
  const double true_log_ref = std::log(law(f.law.reference_temperature));
  const bool in3 = std::abs(f.report.values[0] - true_log_ref) <= 3 * f.report.std_errors[0] &&
                   std::abs(f.report.values[1] - tx[1]) <= 3 * f.report.std_errors[1];
  ctx.check_true("round trip: Arrhenius law recovered within 3 SE", "abs(fit - truth) <= 3 SE", in3 ? "yes" : "no", in3,
                 "3 standard errors: 99.7 % of a Gaussian estimate; seed fixed");
  ctx.we_got(fmt::format("Fit (c), Arrhenius round trip: 14 temperatures 400..530 C, sigma(ln y) = {:g}, chi2 = {:.2f} "
                         "for {} degrees of freedom:\n\n",
                         log_sigma, f.report.chi2, f.report.dof) +
             param_table(f.report, {true_log_ref, tx[1]}, "truth"));
  ctx.we_got(
      fmt::format("Fit (c): {} synthetic replicas of the 9 thickness constraints (thesis coefficients plus "
                  "N(0, sigma) noise, mt19937_64 seed {}, own Box-Muller): {:.1f} % of the {} estimates lie "
                  "within 1 SE of the truth (68.3 % expected).",
                  replicas, seed, 100 * frac, total));
}

void coker_fits(SceneContext& ctx) {
  ctx.thesis_states(
      "The correlations 3-4 and 3-5 were built by hand on data the thesis does not publish; it states "
      "yields of 8/10/12 % for 10/20/30 um, roughness 7.2/7.5/8.3 um, cut-off times 0.02/0.08/0.22 and "
      "dry-out times 240/24/14.4 s at 400/503/530 C (3.3.2, 3.4.1).");
  const ck::ThicknessFit fit = thickness_fit(ctx);
  thickness_curves(ctx, fit);
  peak_comparison(ctx, fit);
  arrhenius_fits(ctx);
  round_trips(ctx);
}

WP_REGISTER_SCENE({"coker-fits", "Ceres fits of the Chapter 3 correlations", "Eqs. 3-4, 3-5, sections 3.3.2, 3.4.1"},
                  coker_fits);

}  // namespace
