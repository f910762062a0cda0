// bag_summary: per topic, the message count, and the mean of every numeric
// field of the first level (e.g. linear.x of a Twist), read with catsim::bag.
#include <catsim/bag/bag.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bag_summary BAG\n");
    return 2;
  }
  try {
    catsim::bag::Reader bag(argv[1]);
    struct Sum {
      uint64_t n{0};
      std::map<std::string, double> total;
    };
    std::map<std::string, Sum> sums;
    std::vector<uint64_t> buf;
    bag.forEach([&](const catsim::bag::Message& m) {
      Sum& s = sums[m.conn->topic];
      ++s.n;
      const catsim::msg::TypeInfo* t = catsim::msg::findType(m.conn->type);
      if (!t) return;  // a type this SDK does not know: counted only
      for (auto& [field, text] : catsim::msg::flatten(*t, catsim::bag::decode(*t, m, buf, argv[1])))
        if (field.find('_') == std::string::npos && field.find("stamp") == std::string::npos)
          s.total[field] += catsim::msg::toNumber(text);
    });
    for (auto& [topic, s] : sums) {
      std::printf("%s %llu", topic.c_str(), static_cast<unsigned long long>(s.n));
      for (auto& [field, total] : s.total) std::printf(" %s=%.6g", field.c_str(), total / static_cast<double>(s.n));
      std::printf("\n");
    }
  } catch (const catsim::Error& e) {
    std::fprintf(stderr, "bag_summary: %s\n", e.what());
    return 1;
  }
  return 0;
}
