// Check-time validation of the fluid section beyond the schema: sizes that must be above 0,
// a mesh file gmsh must read (sound, with the groups the boundary conditions name), and the solver settings by Belos' and Ifpack2's own lists of
// valid parameters, then by building them on a 2 x 2 matrix. Bad input exits 2 before a run
// instead of an exception in the middle of one.
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_AdditiveSchwarz.hpp>
#include <Ifpack2_Factory.hpp>
#include <Ifpack2_Parameters.hpp>
#include <Ifpack2_Relaxation.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <algorithm>
#include <regex>
#include <sstream>

#include "core/deck.hpp"
#include "fluid/fluid_config.hpp"
#include "kernels/fluid/tpetra_types.hpp"
#include "fluid/linear_solver.hpp"
#include "fluid/mesh.hpp"

namespace talus::fluid {

namespace {

// The reason in a Teuchos exception: its first line that is not the throw site or test.
// The site is "<file>:<line>:", an absolute path or a relative one ("./packages/...", as in
// Debian's Trilinos packages).
std::string reason(const std::string& what) {
  static const std::regex site(".*:[0-9]+:");
  std::istringstream in(what);
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && !std::regex_match(l, site) && l.rfind("Throw", 0) != 0) return l;
  return what;
}

// Each entry of `given` must be a parameter of `valid`, of its type or passing its validator.
// Names starting with `free_prefix` are left to the build below.
void check_entries(const Deck& deck, const std::string& key, const Teuchos::ParameterList& given,
                   const Teuchos::ParameterList& valid, const std::string& owner, const std::string& free_prefix = "") {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& name = given.name(it);
    if (!free_prefix.empty() && name.rfind(free_prefix, 0) == 0 && !valid.isParameter(name)) continue;
    auto bad = [&](const std::string& why) {
      throw DeckError("deck " + deck.file + ": key '" + key + "/" + name + "': " + why);
    };
    if (!valid.isParameter(name)) bad("not a parameter of " + owner);
    const auto& entry = given.entry(it);
    const auto& want = valid.getEntry(name);
    if (entry.isList() != want.isList()) bad(want.isList() ? "expected a section" : "expected a value, not a section");
    if (entry.isList()) continue;  // nested lists are judged by the build below
    if (!want.validator().is_null()) {
      try {
        want.validator()->validate(entry, name, key);
      } catch (const std::exception& e) {
        bad("rejected by " + owner + ": " + reason(e.what()));
      }
    } else if (entry.getAny(false).type() != want.getAny(false).type()) {
      bad("expected a " + want.getAny(false).typeName() + " (" + owner + "), got a " + entry.getAny(false).typeName());
    }
  }
}

// `build` throws on `all`: the key of the first entry that alone makes it throw, else `key`.
template <class F>
std::string culprit(const std::string& key, const Teuchos::ParameterList& all, F&& build) {
  for (auto it = all.begin(); it != all.end(); ++it) {
    Teuchos::ParameterList one;
    one.setEntry(all.name(it), all.entry(it));
    try {
      build(one);
    } catch (const std::exception&) {
      return key + "/" + all.name(it);
    }
  }
  return key;
}

}  // namespace

void check_fluid(const Deck& deck) {
  const FluidConfig cfg = config_from_deck(deck);
  auto bad = [&](const std::string& key, const std::string& why) {
    throw DeckError("deck " + deck.file + ": key '" + key + "': " + why);
  };
  // The schema's ranges include 0; these divide or set a mesh size.
  for (const char* key : {"fluid/density", "fluid/viscosity", "fluid/dt", "fluid/mesh/h"})
    if (!(deck.num(key) > 0)) bad(key, "must be above 0");
  if (cfg.mesh.type == "file") {
    const MeshFileCheck mf = check_mesh_file(cfg.mesh.file);
    if (!mf.unreadable.empty()) bad("fluid/mesh/file", "gmsh cannot read '" + cfg.mesh.file + "': " + mf.unreadable);
    if (!mf.unsound.empty()) bad("fluid/mesh/file", "'" + cfg.mesh.file + "' is not a usable mesh: " + mf.unsound);
    for (const auto& bc : cfg.bcs)  // the built-in geometries' groups: check_bc_groups
      if (std::find(mf.groups.begin(), mf.groups.end(), bc.group) == mf.groups.end()) {
        std::string have;
        for (const auto& g : mf.groups) have += " " + g;
        bad("fluid/bc/" + bc.group, "no boundary group of that name in the mesh (have:" + have + ")");
      }
  }
  if (deck.text("fluid/grain_pressure") == "refreshed" && deck.text("fluid/grain_drag") == "held")
    bad("fluid/grain_pressure", "'refreshed' refreshes the drag too: it needs fluid/grain_drag: refreshed, not held");
  if (cfg.solver != "belos") return;  // KLU2 takes no parameter list
  Belos::SolverFactory<scalar_t, mv_t, op_t> factory;
  Teuchos::RCP<Belos::SolverManager<scalar_t, mv_t, op_t>> krylov;
  try {
    krylov = factory.create(cfg.krylov, Teuchos::parameterList());
  } catch (const std::exception&) {
    std::string names;
    for (const auto& n : factory.supportedSolverNames()) names += (names.empty() ? "" : ", ") + n;
    bad("fluid/krylov", "'" + cfg.krylov + "' is not a Belos solver (Belos has: " + names + ")");
  }
  check_entries(deck, "fluid/belos", cfg.belos, *krylov->getValidParameters(), "Belos " + cfg.krylov);
  auto belos = [&](const Teuchos::ParameterList& pl) { factory.create(cfg.krylov, Teuchos::rcp(new Teuchos::ParameterList(pl))); };
  try {
    belos(cfg.belos);
  } catch (const std::exception& e) {
    bad(culprit("fluid/belos", cfg.belos, belos), "Belos " + cfg.krylov + " rejects it: " + reason(e.what()));
  }
  if (cfg.preconditioner == "NONE" || cfg.preconditioner == "KLU2") {
    if (deck.has("fluid/ifpack2")) bad("fluid/ifpack2", "is for Ifpack2 preconditioners, not " + cfg.preconditioner);
    return;
  }
  // Values (an unknown inner preconditioner, relaxation type): set up on a 2 x 2 identity.
  using row_t = Tpetra::RowMatrix<scalar_t, lo_t, go_t, fnode_t>;
  auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  auto map = Teuchos::rcp(new map_t(2, 0, comm));
  auto A = Teuchos::rcp(new crs_t(map, 1));
  for (go_t i = 0; i < 2; ++i) A->insertGlobalValues(i, Teuchos::tuple<go_t>(i), Teuchos::tuple<scalar_t>(1.0));
  A->fillComplete();
  auto prec = Ifpack2::Factory::create(cfg.preconditioner, Teuchos::RCP<const row_t>(A));
  // Ifpack2's list of valid parameters, and those of the preconditioners that keep their own.
  Teuchos::ParameterList valid;
  Ifpack2::getValidParameters(valid);
  if (auto* p = dynamic_cast<Ifpack2::AdditiveSchwarz<row_t>*>(prec.get())) valid.setParameters(*p->getValidParameters());
  if (auto* p = dynamic_cast<Ifpack2::Relaxation<row_t>*>(prec.get())) valid.setParameters(*p->getValidParameters());
  // AdditiveSchwarz reads "schwarz: ..." keys (its inner preconditioner's name and list) that
  // neither list has in 13.2: those are judged by the set-up alone.
  check_entries(deck, "fluid/ifpack2", cfg.ifpack2, valid, "Ifpack2", cfg.preconditioner == "SCHWARZ" ? "schwarz: " : "");
  auto ifpack2 = [&](const Teuchos::ParameterList& pl) {
    auto p = Ifpack2::Factory::create(cfg.preconditioner, Teuchos::RCP<const row_t>(A));
    p->setParameters(pl);
    p->initialize();
    p->compute();
  };
  try {
    ifpack2(cfg.ifpack2);
  } catch (const std::exception& e) {
    bad(culprit("fluid/ifpack2", cfg.ifpack2, ifpack2), "Ifpack2 " + cfg.preconditioner + " rejects it: " + reason(e.what()));
  }
}

}  // namespace talus::fluid
