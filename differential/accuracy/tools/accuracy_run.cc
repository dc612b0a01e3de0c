// accuracy_run: the search for every operation's worst input, the uniform
// sample beside it, the certificate (differential/accuracy/README.md).
//
//   accuracy_run                                  every op, ours, default budget; fails above a bound
//   accuracy_run --twins --json F --markdown F    the certificate, MuJoCo and Eigen columns too
//   accuracy_run --replay lib/results/accuracy.json   re-evaluate every witness against its bound
//   accuracy_run --list                           the ops, their bounds and domains
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <regex>
#include <thread>

#include "transforms_accuracy/certificate.h"

using namespace transforms::accuracy;

namespace {

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << text;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename to " + path);
}

std::string quote(int argc, char** argv) {
  std::string s = "build/release/differential/accuracy/accuracy_run";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

// The candidate's error at each of `witnesses`, kept as its worst if larger.
void cross_examine(const Op& op, const Candidate& candidate,
                   const std::vector<std::vector<double>>& witnesses, Worst& worst) {
  std::vector<double> out(static_cast<std::size_t>(op.output_size()));
  for (const std::vector<double>& x : witnesses) {
    candidate(x.data(), out.data());
    const Error e = measure(op, x.data(), out.data());
    if (e.rel_eps > worst.error.rel_eps) worst.error = e, worst.input = x;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"accuracy_run: every operation of lib/ against an MPFR reference, its worst input searched"};
  long budget = 4000;
  std::string seed_text = "1";
  int jobs = 2;
  std::string filter, json_path, markdown_path, replay_path;
  bool twins = false, list = false;
  app.add_option("--budget", budget, "evaluations per op, for the search and again for the sample")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", seed_text, "seed (a number, or 'random': printed either way)");
  app.add_option("--jobs", jobs, "ops measured in parallel")->check(CLI::Range(1, 64));
  app.add_option("--ops", filter, "only ops whose name matches this regular expression");
  app.add_flag("--twins", twins, "also measure MuJoCo's and Eigen's twins");
  app.add_option("--json", json_path, "write the certificate JSON here");
  app.add_option("--markdown", markdown_path, "write the certificate Markdown here");
  app.add_option("--replay", replay_path, "re-evaluate the witnesses of this certificate, nothing else");
  app.add_flag("--list", list, "list the ops and exit");
  std::string render_path;
  app.add_option("--render", render_path, "write --markdown from this certificate JSON, nothing else");
  CLI11_PARSE(app, argc, argv);

  try {
    if (list) {
      for (const Op& op : all_ops())
        std::printf("%-34s %-20s bound %-8g %s\n", op.name.c_str(), op.header.c_str(), op.bound,
                    op.domain_doc.c_str());
      return 0;
    }
    if (!render_path.empty()) {
      std::ifstream f(render_path);
      if (!f) throw std::runtime_error("cannot read " + render_path);
      if (markdown_path.empty()) throw std::invalid_argument("--render needs --markdown FILE");
      write_atomically(markdown_path, to_markdown(nlohmann::json::parse(f)));
      return 0;
    }
    if (!replay_path.empty()) {
      std::ifstream f(replay_path);
      if (!f) throw std::runtime_error("cannot read " + replay_path);
      const auto certificate = nlohmann::json::parse(f);
      int failures = 0;
      const auto replays = replay(certificate);
      for (const Replay& r : replays) {
        if (!r.ok) {
          ++failures;
          std::printf("EXCEEDS %s (%s): %.4g eps > bound %g, %.4g ulps, at %s\n", r.op.c_str(),
                      r.which.c_str(), r.error.rel_eps, r.bound, r.error.ulps, r.input.c_str());
        }
      }
      std::printf("replayed %zu witnesses of %zu ops: %d above their bound\n", replays.size(),
                  all_ops().size(), failures);
      return failures == 0 ? 0 : 1;
    }

    std::uint64_t seed = 0;
    if (seed_text == "random") {
      seed = std::random_device{}();
    } else {
      std::size_t used = 0;
      seed = std::stoull(seed_text, &used);
      if (used != seed_text.size()) throw std::invalid_argument("--seed: not a number: " + seed_text);
    }
    std::vector<const Op*> chosen;
    const std::regex re(filter.empty() ? ".*" : filter);
    for (const Op& op : all_ops())
      if (std::regex_search(op.name, re)) chosen.push_back(&op);
    if (chosen.empty()) throw std::invalid_argument("--ops '" + filter + "' matches no operation");
    std::printf("accuracy_run: %zu ops, budget %ld, seed %llu (replay: --seed %llu --budget %ld)\n",
                chosen.size(), budget, static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed), budget);
    std::fflush(stdout);

    std::vector<OpResult> results(chosen.size());
    std::atomic<std::size_t> next{0};
    std::mutex print;
    const auto start = std::chrono::steady_clock::now();
    auto worker = [&] {
      for (std::size_t i = next++; i < chosen.size(); i = next++) {
        const Op& op = *chosen[i];
        const auto t0 = std::chrono::steady_clock::now();
        OpResult r;
        r.op = &op;
        r.ours = run(op, op.ours, budget, seed);
        if (twins && op.mujoco) r.mujoco = run(op, op.mujoco, budget, seed);
        if (twins && op.eigen) r.eigen = run(op, op.eigen, budget, seed);
        // Each candidate is also measured at the others' witnesses: the
        // searches climb different hills, and a worst case one found is a
        // fact about the others too.
        std::vector<std::vector<double>> witnesses;
        for (const Outcome* o : {&r.ours, r.mujoco ? &*r.mujoco : nullptr, r.eigen ? &*r.eigen : nullptr}) {
          if (o == nullptr) continue;
          for (const Worst* w : {&o->search, &o->sample})
            if (!w->input.empty()) witnesses.push_back(w->input);
        }
        cross_examine(op, op.ours, witnesses, r.ours.search);
        if (r.mujoco) cross_examine(op, op.mujoco, witnesses, r.mujoco->search);
        if (r.eigen) cross_examine(op, op.eigen, witnesses, r.eigen->search);
        r.verified = verify(op, op.ours, r.ours.search.input);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        {
          const std::lock_guard lock(print);
          std::printf("%-4s %-34s search %10.4g eps  sample %10.4g eps  bound %-8g %5.1f s  at %s\n",
                      r.ours.search.error.rel_eps <= op.bound ? "ok" : "FAIL", op.name.c_str(),
                      r.ours.search.error.rel_eps, r.ours.sample.error.rel_eps, op.bound, r.seconds,
                      format_input(op, r.ours.search.input.data()).c_str());
          std::fflush(stdout);
        }
        results[i] = std::move(r);
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < std::min<int>(jobs, static_cast<int>(chosen.size())); ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    int failures = 0;
    for (const OpResult& r : results) {
      if (!(r.ours.search.error.rel_eps <= r.op->bound) || !(r.ours.sample.error.rel_eps <= r.op->bound)) ++failures;
    }
    const auto certificate = to_json(results, budget, seed, quote(argc, argv));
    if (!json_path.empty()) write_atomically(json_path, certificate.dump(1) + "\n");
    if (!markdown_path.empty()) write_atomically(markdown_path, to_markdown(certificate));
    std::printf("accuracy_run: %zu ops in %.1f s, %d above their bound (seed %llu)\n", results.size(),
                seconds, failures, static_cast<unsigned long long>(seed));
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accuracy_run: %s\n", e.what());
    return 2;
  }
}
