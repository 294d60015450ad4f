// Which Tpetra/Belos/Ifpack2 operation gives different bits on two backends (or thread
// counts)? Prints one hash per operation on fixed data; run on each build and diff.
//   kernel_bits [--kokkos-threads=N] [n]
// A diagnostic for tests/backend/ (docs/reliability.md, "Serial and OpenMP"), not a test:
// it asserts nothing, the comparison is between runs.
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using map_t = Tpetra::Map<>;
using mv_t = Tpetra::MultiVector<double>;
using crs_t = Tpetra::CrsMatrix<double>;
using op_t = Tpetra::Operator<double>;
using go_t = map_t::global_ordinal_type;

static uint64_t fnv(uint64_t h, double v) {
  unsigned char b[8];
  std::memcpy(b, &v, 8);
  for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  return h;
}
static uint64_t hash_mv(const mv_t& x) {
  auto h = x.getLocalViewHost(Tpetra::Access::ReadOnly);
  uint64_t s = 1469598103934665603ull;
  for (size_t j = 0; j < h.extent(1); ++j)
    for (size_t i = 0; i < h.extent(0); ++i) s = fnv(s, h(i, j));
  return s;
}
static void fill(mv_t& x, double a) {
  auto h = x.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t j = 0; j < h.extent(1); ++j)
    for (size_t i = 0; i < h.extent(0); ++i) {
      const double g = double(x.getMap()->getGlobalElement(i));
      h(i, j) = std::sin(a * g + 0.7 * j) + 1e-3 * std::cos(0.013 * g * g);
    }
}

int main(int argc, char** argv) {
  Tpetra::ScopeGuard scope(&argc, &argv);
  const go_t n = argc > 1 && std::strncmp(argv[argc - 1], "--", 2) ? std::atoll(argv[argc - 1]) : 20000;
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new map_t(n, 0, comm));
  const bool root = comm->getRank() == 0;
  auto say = [&](const char* what, uint64_t h) { if (root) std::printf("%-28s %016llx\n", what, (unsigned long long)h); };
  if (root)
    std::printf("execution space %s, concurrency %d, n %lld\n", map_t::node_type::execution_space::name(),
                map_t::node_type::execution_space().concurrency(), (long long)n);

  mv_t x(map, 1), y(map, 1), X(map, 5);
  fill(x, 0.37);
  fill(y, 0.11);
  fill(X, 0.05);
  Teuchos::Array<double> r(1), R(5);
  x.dot(y, r());
  say("dot", fnv(0, r[0]));
  x.norm2(r());
  say("norm2", fnv(0, r[0]));
  x.norm1(r());
  say("norm1", fnv(0, r[0]));
  X.norm2(R());
  uint64_t hs = 0;
  for (double v : R) hs = fnv(hs, v);
  say("norm2 (5 columns)", hs);
  // Belos' block inner products (MvTransMv: KokkosBlas::gemm) and updates (MvTimesMatAddMv).
  Teuchos::SerialDenseMatrix<int, double> G(5, 5);
  Belos::MultiVecTraits<double, mv_t>::MvTransMv(1.0, X, X, G);
  hs = 0;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) hs = fnv(hs, G(i, j));
  say("MvTransMv (gemm)", hs);
  mv_t Z(map, 5);
  Belos::MultiVecTraits<double, mv_t>::MvTimesMatAddMv(0.5, X, G, 0.0, Z);
  say("MvTimesMatAddMv (gemm)", hash_mv(Z));

  // A nonsymmetric 2D 5-point operator with an upwind term (like the fluid's convection).
  const go_t m = static_cast<go_t>(std::sqrt(double(n)));
  auto A = Teuchos::rcp(new crs_t(map, 5));
  for (size_t i = 0; i < map->getNodeNumElements(); ++i) {
    const go_t g = map->getGlobalElement(i);
    std::vector<go_t> c{g};
    std::vector<double> v{4.2 + 0.1 * std::sin(0.3 * g)};
    for (go_t d : {go_t(-1), go_t(1), -m, m})
      if (g + d >= 0 && g + d < n) {
        c.push_back(g + d);
        v.push_back(d < 0 ? -1.3 : -0.7);
      }
    A->insertGlobalValues(g, Teuchos::ArrayView<const go_t>(c), Teuchos::ArrayView<const double>(v));
  }
  A->fillComplete();
  A->apply(x, y);
  say("CrsMatrix apply (spmv)", hash_mv(y));
  {  // The same product summed here, row by row in stored order (what spmv should do).
    auto lm = A->getLocalMatrixHost();
    auto hx = x.getLocalViewHost(Tpetra::Access::ReadOnly);  // one rank: column map == row map
    uint64_t hm = 1469598103934665603ull, hl = hm;
    for (size_t k = 0; k < lm.values.extent(0); ++k) hm = fnv(fnv(hm, lm.values(k)), double(lm.graph.entries(k)));
    for (size_t i = 0; i + 1 < lm.graph.row_map.extent(0); ++i) {
      double sum = 0;
      for (size_t k = lm.graph.row_map(i); k < lm.graph.row_map(i + 1); ++k) sum += lm.values(k) * hx(lm.graph.entries(k), 0);
      hl = fnv(hl, sum);
    }
    say("local matrix entries", hm);
    say("spmv summed in row order", comm->getSize() == 1 ? hl : 0);
  }

  using row_t = Tpetra::RowMatrix<double>;
  auto prec = Ifpack2::Factory::create<row_t>("RILUK", Teuchos::RCP<const row_t>(A));
  Teuchos::ParameterList pl;
  pl.set("fact: iluk level-of-fill", 1);
  prec->setParameters(pl);
  prec->initialize();
  prec->compute();
  prec->apply(x, y);
  say("RILUK(1) apply", hash_mv(y));

  auto b = Teuchos::rcp(new mv_t(map, 1)), sol = Teuchos::rcp(new mv_t(map, 1));
  fill(*b, 0.21);
  auto bp = Teuchos::rcp(new Teuchos::ParameterList);
  bp->set("Maximum Iterations", 40);
  bp->set("Convergence Tolerance", 1e-300);  // a fixed number of iterations
  bp->set("Num Blocks", 40);
  Belos::SolverFactory<double, mv_t, op_t> factory;
  auto solver = factory.create("GMRES", bp);
  auto problem = Teuchos::rcp(new Belos::LinearProblem<double, mv_t, op_t>(A, sol, b));
  problem->setRightPrec(prec);
  problem->setProblem();
  solver->setProblem(problem);
  solver->solve();
  say("GMRES(40) + RILUK solution", hash_mv(*sol));
  return 0;
}
