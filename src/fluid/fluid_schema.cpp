// The fluid section of the deck: every key with its default, range and documentation, the
// checks across the mesh size keys, and the translation of a validated deck into FluidConfig.
#include <algorithm>
#include <stdexcept>

#include "core/deck.hpp"
#include "fluid/fluid_config.hpp"

namespace talus {

namespace {

void fluid_schema(Schema& s) {
  const double inf = std::numeric_limits<double>::infinity();
  s.section("fluid", "volume-averaged Navier-Stokes fluid (absent: dry run, no fluid objects)",
            true);
  s.text("fluid/case", "none",
         "fluid-only benchmark run by `talus run` when the deck has no grains",
         {"poiseuille", "kovasznay", "cavity", "cylinder", "rest", "none"});
  s.num("fluid/density", 1000.0, "fluid density rho_f (kg/m^3)", 0.0, inf);
  s.num("fluid/viscosity", 1e-3, "dynamic viscosity eta (Pa s)", 0.0, inf);
  s.array("fluid/gravity", "[0, 0]", "gravity acting on the fluid (m/s^2)", 2);
  s.flag("fluid/steady", false, "solve for the steady state instead of time stepping");
  s.num("fluid/dt", 0.01, "fluid time step (s)", 0.0, inf);
  s.num("fluid/end_time", 1.0, "end time of a fluid-only transient case (s)", 0.0, inf);
  s.integer("fluid/output_every", 0, "snapshot every n fluid steps (0: first and last only)", 0,
            1000000000);
  s.text("fluid/pressure_form", "total",
         "total: -grad p (paper eq. 2); phase: -phi grad p (grains' pressure-gradient share folded "
         "in)",
         {"total", "phase"});
  s.text("fluid/convection", "conservative",
         "convective term: div(rho v v / phi) (conservative) or rho (v/phi).grad v (advective)",
         {"conservative", "advective"});

  s.section("fluid/nonlinear", "Newton or Picard iterations per step");
  s.text("fluid/nonlinear/method", "newton", "linearisation of the convective term",
         {"newton", "picard"});
  s.num("fluid/nonlinear/tol", 1e-8, "relative residual reduction that ends the iterations", 0.0,
        1.0);
  s.num("fluid/nonlinear/abs_tol", 1e-12, "absolute residual norm that ends the iterations", 0.0,
        inf);
  s.integer("fluid/nonlinear/max_iterations", 30, "iteration limit per step", 1, 10000);
  s.flag("fluid/nonlinear/reuse_factorisation", true,
         "time steps: the step's first Jacobian and its factorisation (KLU2) or preconditioner (Belos) "
         "serve its later iterations (a chord iteration); each step still starts from a fresh one");
  s.num("fluid/nonlinear/pseudo_dt", 0.0,
        "steady solves: first pseudo-time step of pseudo-transient continuation (0: plain Newton)",
        0.0, inf);

  s.section("fluid/stabilization", "SUPG / PSPG / LSIC factors multiplying the default tau");
  s.num("fluid/stabilization/supg", 1.0, "factor on tau_SUPG", 0.0, 100.0);
  s.num("fluid/stabilization/pspg", 1.0, "factor on tau_PSPG", 0.0, 100.0);
  s.num("fluid/stabilization/lsic", 1.0, "factor on tau_LSIC = h^2 / (8 tau)", 0.0, 100.0);
  s.num("fluid/stabilization/viscous", 12.0,
        "c in the viscous limit tau = h^2 / (c nu) (12: Franca-Frey m_k = 1/3 for P1)", 0.0,
        1000.0);
  s.text("fluid/stabilization/projection", "none",
         "residual in SUPG/PSPG: none (full r_M) or orthogonal (r_M minus its lumped L2 "
         "projection on P1, Codina 2000; lagged, updated every nonlinear iteration)",
         {"none", "orthogonal"});

  s.text("fluid/solver", "belos", "linear solver: Belos Krylov + Ifpack2, or KLU2 (direct, factored on one rank)",
         {"belos", "klu2"});
  s.text("fluid/krylov", "GMRES", "Belos solver name (GMRES, TFQMR, BICGSTAB, ...)");
  s.text("fluid/preconditioner", "RILUK",
         "Belos' preconditioner: an Ifpack2 one, or KLU2 (a factorisation kept for fluid/direct/lag "
         "set-ups, factored on one rank)",
         {"RILUK", "ILUT", "SCHWARZ", "RELAXATION", "KLU2", "NONE"});
  s.free("fluid/belos", "Belos parameter list, passed as is (e.g. Maximum Iterations, Num Blocks)");
  s.free("fluid/ifpack2", "Ifpack2 parameter list, passed as is (e.g. fact: iluk level-of-fill)");
  s.flag("fluid/verbose", false, "print every nonlinear and linear iteration");
  s.section("fluid/direct", "KLU2 (fluid/solver klu2)");
  s.integer("fluid/direct/refresh_every", 50,
            "factorisations between fresh pivot choices: the others keep the last pivots "
            "(klu_refactor, 4x cheaper), refreshed at once if rcond falls below 1e-2 of the "
            "fresh one's; 1: fresh pivots every time",
            1, 1000000);
  s.integer("fluid/direct/lag", 20,
            "fluid/preconditioner KLU2: set-ups (time steps, with fluid/nonlinear/"
            "reuse_factorisation) that one factorisation serves before a fresh one",
            1, 1000000);
  s.text("fluid/direct/ordering", "amd",
         "KLU2's fill-reducing ordering (its fill: fluid.klu_lu_nonzeros in the summary)", {"amd", "colamd"});

  s.section("fluid/mesh", "gmsh mesh built on rank 0, or a .msh file");
  s.text("fluid/mesh/type", "rectangle", "geometry", {"rectangle", "channel_cylinder", "file"});
  s.text("fluid/mesh/file", "",
         "gmsh .msh file (type file); boundary groups are its physical names");
  s.array("fluid/mesh/origin", "[0, 0]", "lower-left corner (m)", 2);
  s.array("fluid/mesh/size", "[1, 1]", "width and height (m)", 2);
  s.num("fluid/mesh/h", 0.05, "element size (m); with h_far, the size in fine_box", 0.0, inf);
  s.flag("fluid/mesh/structured", false, "transfinite rectangle with `cells` divisions");
  s.array("fluid/mesh/cells", "[20, 20]", "divisions along x and y (structured)", 2);
  s.text("fluid/mesh/arrangement", "AlternateLeft", "triangle arrangement (structured)",
         {"Left", "Right", "AlternateLeft", "AlternateRight"});
  s.num("fluid/mesh/grading", 1.0, "gmsh Bump coefficient (<1: finer at both ends; structured)",
        0.0, inf);
  s.array("fluid/mesh/refine_box", "[0, 0, 0, 0]", "xmin ymin xmax ymax of the refinement box", 4);
  s.num("fluid/mesh/refine_h", 0.0,
        "element size inside the refinement box, at most h (0: none); it grows to h over 4 h", 0.0, inf);
  s.num("fluid/mesh/h_far", 0.0,
        "graded rectangle: the size grows linearly from h in fine_box to h_far at grow_length from "
        "it (0: h everywhere; unstructured rectangles)",
        0.0, inf);
  s.array("fluid/mesh/fine_box", "[0, 0, 0, 0]",
          "xmin ymin xmax ymax of the region kept at h when h_far is set (a column and its runout)", 4);
  s.num("fluid/mesh/grow_length", 0.0, "distance from fine_box at which the size reaches h_far (m)", 0.0,
        inf);
  s.array("fluid/mesh/cylinder_center", "[0.2, 0.2]", "cylinder centre (channel_cylinder)", 2);
  s.num("fluid/mesh/cylinder_radius", 0.05, "cylinder radius (m)", 0.0, inf);
  s.num("fluid/mesh/cylinder_h", 0.005, "element size on the cylinder (m)", 0.0, inf);
  s.num("fluid/mesh/growth", 0.2, "size growth per unit distance from the cylinder", 0.0, inf);

  s.section("fluid/bc", "boundary conditions by physical group name, applied in deck order");
  s.section("fluid/bc/*",
            "one boundary group (rectangle: bottom right top left; channel: inlet "
            "outlet walls cylinder)");
  s.text("fluid/bc/*/type", "noslip",
         "noslip | slip (zero normal velocity) | velocity | pressure (normal traction -p n, zero "
         "tangential velocity) | outflow (traction free)",
         {"noslip", "slip", "velocity", "pressure", "outflow"});
  s.text("fluid/bc/*/profile", "uniform",
         "velocity profile: uniform, parabolic along the group "
         "(peak = velocity), kovasznay (exact, Re = rho/eta)",
         {"uniform", "parabolic", "kovasznay"});
  s.array("fluid/bc/*/velocity", "[0, 0]", "prescribed velocity or parabola peak (m/s)", 2);
  s.num("fluid/bc/*/pressure", 0.0, "prescribed pressure (Pa, type pressure)");
  s.num("fluid/bc/*/backflow", 1.0,
        "pressure and outflow: where the fluid flows in, the traction beta rho (u.n)_- v "
        "(beta >= 1/2 lets no kinetic energy in; 0: none, as runs before this key)",
        0.0, inf)
      .before = "0";

  s.section("fluid/pressure_pin", "fix the pressure level at one node when no condition does");
  s.text("fluid/pressure_pin/mode", "auto", "auto: pin when no pressure/outflow boundary",
         {"auto", "on", "off"});
  s.array("fluid/pressure_pin/point", "[0, 0]", "the node nearest this point has p = 0", 2);

  s.num("fluid/porosity_min", 0.2,
        "immersed columns: the coupled nodal porosity is clamped from below to this (logged)", 0.01, 1.0);
  s.text("fluid/grain_drag", "refreshed",
         "immersed columns, grain steps between two fluid steps: refreshed (the drag at the grains' "
         "velocities now, the fluid and drag coefficients of the last exchange held) or held (the "
         "exchange's forces, as before)",
         {"refreshed", "held"});
  s.text("fluid/grain_pressure", "held",
         "immersed columns, grain steps between two fluid steps, with grain_drag refreshed: held (the "
         "pressure force of the last exchange) or refreshed (the pore fluid's response to the grains' "
         "velocity change too: the force refreshed with k / phi^2 instead of k, docs/coupling.md)",
         {"held", "refreshed"});

  s.section("fluid/porosity",
            "initial porosity of fluid-only cases: base + amp sin(2 pi x/l) cos(2 pi y/l)");
  s.num("fluid/porosity/base", 1.0, "mean porosity", 0.0, 1.0);
  s.num("fluid/porosity/amplitude", 0.0, "amplitude of the porosity modulation", 0.0, 1.0);
  s.num("fluid/porosity/wavelength", 1.0, "wavelength l of the modulation (m)", 0.0, inf);
}

// A box [xmin ymin xmax ymax] that has an inside and overlaps the rectangle.
std::string box_error(const std::vector<double>& b, const std::vector<double>& o, const std::vector<double>& s) {
  if (!(b[0] < b[2] && b[1] < b[3])) return "needs xmin < xmax and ymin < ymax";
  if (b[2] <= o[0] || b[0] >= o[0] + s[0] || b[3] <= o[1] || b[1] >= o[1] + s[1])
    return "lies outside the rectangle [origin, origin + size]";
  return "";
}

// The size fields' keys together: a refinement finer than h, a grading coarser than h, each
// with a box in the rectangle; grading keys without h_far would be silently ignored.
void check_mesh_sizes(const Deck& deck) {
  if (!deck.has("fluid")) return;
  auto bad = [&](const std::string& key, const std::string& why) {
    throw DeckError("deck " + deck.file + ": key '" + key + "': " + why);
  };
  const double h = deck.num("fluid/mesh/h"), h_far = deck.num("fluid/mesh/h_far");
  const auto origin = deck.array("fluid/mesh/origin"), size = deck.array("fluid/mesh/size");
  const bool rectangle = deck.text("fluid/mesh/type") == "rectangle" && !deck.flag("fluid/mesh/structured");
  if (deck.num("fluid/mesh/refine_h") > 0) {
    if (deck.num("fluid/mesh/refine_h") > h) bad("fluid/mesh/refine_h", "must not exceed fluid/mesh/h (the size outside the box)");
    const std::string why = box_error(deck.array("fluid/mesh/refine_box"), origin, size);
    if (!why.empty()) bad("fluid/mesh/refine_box", why);
  }
  if (h_far == 0) {
    const auto box = deck.array("fluid/mesh/fine_box");
    if (std::any_of(box.begin(), box.end(), [](double v) { return v != 0; }))
      bad("fluid/mesh/fine_box", "has no effect without fluid/mesh/h_far");
    if (deck.num("fluid/mesh/grow_length") != 0) bad("fluid/mesh/grow_length", "has no effect without fluid/mesh/h_far");
    return;
  }
  if (!rectangle) bad("fluid/mesh/h_far", "grades unstructured rectangles only (fluid/mesh/type rectangle)");
  if (h_far < h) bad("fluid/mesh/h_far", "must be at least fluid/mesh/h (the finest size)");
  const std::string why = box_error(deck.array("fluid/mesh/fine_box"), origin, size);
  if (!why.empty()) bad("fluid/mesh/fine_box", why);
  if (!(deck.num("fluid/mesh/grow_length") > 0)) bad("fluid/mesh/grow_length", "must be above 0 with fluid/mesh/h_far");
}

// Boundary conditions name groups of the mesh: the built-in geometries' groups are known
// here; a gmsh file's are checked when it is read (FluidSolver, the same message).
void check_bc_groups(const Deck& deck) {
  if (!deck.has("fluid/bc")) return;
  const std::string type = deck.text("fluid/mesh/type");
  std::vector<std::string> groups;
  if (type == "rectangle") groups = {"bottom", "right", "top", "left"};
  else if (type == "channel_cylinder") groups = {"inlet", "outlet", "walls", "cylinder"};
  else return;
  for (const auto& name : deck.names("fluid/bc"))
    if (std::find(groups.begin(), groups.end(), name) == groups.end()) {
      std::string have;
      for (const auto& g : groups) have += " " + g;
      throw DeckError("deck " + deck.file + ": key 'fluid/bc/" + name + "': no boundary group of that name in the " +
                      type + " mesh (have:" + have + ")");
    }
}

}  // namespace

[[maybe_unused]] const bool fluid_registered = register_schema(5, fluid_schema);
[[maybe_unused]] const bool mesh_checked = register_deck_check("*", check_mesh_sizes);
[[maybe_unused]] const bool bc_checked = register_deck_check("*", check_bc_groups);

namespace fluid {

namespace {

BcType bc_type(const std::string& t) {
  if (t == "noslip") return BcType::NoSlip;
  if (t == "slip") return BcType::Slip;
  if (t == "velocity") return BcType::Velocity;
  if (t == "pressure") return BcType::Pressure;
  if (t == "outflow") return BcType::Outflow;
  throw DeckError("fluid/bc: unknown type '" + t + "'");
}

Profile profile(const std::string& p) {
  if (p == "parabolic") return Profile::Parabolic;
  if (p == "kovasznay") return Profile::Kovasznay;
  return Profile::Uniform;
}

void copy2(const std::vector<double>& a, double* d, size_t n = 2) {
  for (size_t i = 0; i < n && i < a.size(); ++i) d[i] = a[i];
}

}  // namespace

FluidConfig config_from_deck(const Deck& deck) {
  FluidConfig c;
  c.deck_file = deck.file;
  if (!deck.has("fluid")) return c;
  c.case_name = deck.text("fluid/case");
  c.density = deck.num("fluid/density");
  c.viscosity = deck.num("fluid/viscosity");
  copy2(deck.array("fluid/gravity"), c.gravity);
  c.steady = deck.flag("fluid/steady");
  c.dt = deck.num("fluid/dt");
  c.end_time = deck.num("fluid/end_time");
  c.output_every = deck.integer("fluid/output_every");
  c.pressure_form =
      deck.text("fluid/pressure_form") == "phase" ? PressureForm::Phase : PressureForm::Total;
  c.convection = deck.text("fluid/convection") == "advective" ? Convection::Advective
                                                              : Convection::Conservative;
  c.newton = deck.text("fluid/nonlinear/method") == "newton";
  c.nl_rtol = deck.num("fluid/nonlinear/tol");
  c.nl_atol = deck.num("fluid/nonlinear/abs_tol");
  c.nl_max_iterations = deck.integer("fluid/nonlinear/max_iterations");
  c.pseudo_dt = deck.num("fluid/nonlinear/pseudo_dt");
  c.reuse_factorisation = deck.flag("fluid/nonlinear/reuse_factorisation");
  c.c_supg = deck.num("fluid/stabilization/supg");
  c.c_pspg = deck.num("fluid/stabilization/pspg");
  c.c_lsic = deck.num("fluid/stabilization/lsic");
  c.c_visc = deck.num("fluid/stabilization/viscous");
  c.projection = deck.text("fluid/stabilization/projection") == "orthogonal"
                     ? SubscaleProjection::Orthogonal
                     : SubscaleProjection::None;
  c.solver = deck.text("fluid/solver");
  c.direct_refresh_every = deck.integer("fluid/direct/refresh_every");
  c.direct_lag = deck.integer("fluid/direct/lag");
  c.direct_ordering = deck.text("fluid/direct/ordering");
  c.krylov = deck.text("fluid/krylov");
  c.preconditioner = deck.text("fluid/preconditioner");
  if (deck.has("fluid/belos")) c.belos = deck.list("fluid/belos");
  if (deck.has("fluid/ifpack2")) c.ifpack2 = deck.list("fluid/ifpack2");
  c.verbose_solver = deck.flag("fluid/verbose");

  MeshSpec& m = c.mesh;
  m.type = deck.text("fluid/mesh/type");
  m.file = deck.text("fluid/mesh/file");
  copy2(deck.array("fluid/mesh/origin"), m.origin);
  copy2(deck.array("fluid/mesh/size"), m.size);
  m.h = deck.num("fluid/mesh/h");
  m.structured = deck.flag("fluid/mesh/structured");
  auto cells = deck.array("fluid/mesh/cells");
  for (int i = 0; i < 2 && i < static_cast<int>(cells.size()); ++i)
    m.cells[i] = static_cast<int>(cells[i]);
  m.arrangement = deck.text("fluid/mesh/arrangement");
  m.grading = deck.num("fluid/mesh/grading");
  copy2(deck.array("fluid/mesh/refine_box"), m.refine_box, 4);
  m.refine_h = deck.num("fluid/mesh/refine_h");
  m.h_far = deck.num("fluid/mesh/h_far");
  copy2(deck.array("fluid/mesh/fine_box"), m.fine_box, 4);
  m.grow_length = deck.num("fluid/mesh/grow_length");
  copy2(deck.array("fluid/mesh/cylinder_center"), m.cylinder_center);
  m.cylinder_radius = deck.num("fluid/mesh/cylinder_radius");
  m.cylinder_h = deck.num("fluid/mesh/cylinder_h");
  m.growth = deck.num("fluid/mesh/growth");

  if (deck.has("fluid/bc"))
    for (const auto& name : deck.names("fluid/bc")) {
      const std::string p = "fluid/bc/" + name + "/";
      BoundaryCondition bc;
      bc.group = name;
      bc.type = bc_type(deck.text(p + "type"));
      bc.profile = profile(deck.text(p + "profile"));
      copy2(deck.array(p + "velocity"), bc.velocity);
      bc.pressure = deck.num(p + "pressure");
      bc.backflow = deck.num(p + "backflow");
      c.bcs.push_back(bc);
    }
  c.pin_mode = deck.text("fluid/pressure_pin/mode");
  copy2(deck.array("fluid/pressure_pin/point"), c.pin_point);
  c.porosity_base = deck.num("fluid/porosity/base");
  c.porosity_amplitude = deck.num("fluid/porosity/amplitude");
  c.porosity_wavelength = deck.num("fluid/porosity/wavelength");
  return c;
}

}  // namespace fluid
}  // namespace talus
