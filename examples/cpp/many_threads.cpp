// Many queries on one World from several threads: the World's C-space and corner graph are
// built once and shared; solve() is safe to call concurrently. Every answer must equal the
// one-thread answer for the same query and seed.
//   many_threads [QUERIES=200] [THREADS=4]
#include <psoplan/psoplan.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  const int queries = argc > 1 ? std::atoi(argv[1]) : 200;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 4;
  // A 6 x 6 lattice of squares and circles, built in memory.
  std::vector<psoplan::Obstacle> obstacles;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double x = 2.0 * i + 1, y = 2.0 * j + 1;
      obstacles.push_back((i + j) % 2 ? psoplan::make_circle({x, y}, 0.5)
                                      : psoplan::make_polygon({{x - 0.5, y - 0.5}, {x + 0.5, y - 0.5},
                                                               {x + 0.5, y + 0.5}, {x - 0.5, y + 0.5}}));
    }
  psoplan::WorldOptions options;
  options.robot_radius = 0.2;
  options.bounds = psoplan::Box{-1, -1, 13, 13};
  const psoplan::World world(std::move(obstacles), options);

  std::vector<psoplan::Query> query_list;
  for (int k = 0; k < queries; ++k)  // corridors between the obstacles: every point is free
    query_list.push_back({{2.0 * (k % 6), 2.0 * ((k / 6) % 6)}, {2.0 * ((k * 5 + 3) % 6), 2.0 * ((k * 7 + 1) % 6) + 2}});
  auto answer = [&](int k) { return psoplan::solve(world, query_list[k]).path; };

  std::vector<std::vector<psoplan::Point>> together(queries);
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (int k; (k = next++) < queries;) together[k] = answer(k);
    });
  for (std::thread& t : pool) t.join();
  int same = 0, found = 0;
  for (int k = 0; k < queries; ++k) {
    const std::vector<psoplan::Point> alone = answer(k);
    same += alone == together[k];
    found += !alone.empty();
  }
  std::cout << queries << " queries on " << threads << " threads: " << found << " paths, " << same
            << " identical to the one-thread run\n";
  return same == queries && found == queries ? 0 : 1;
}
