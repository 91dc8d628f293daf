// Deliberately breaks every promise of the core, so the symbol gate is seen to fail.
#include <stdexcept>
#include <typeinfo>

struct Polymorphic {
  virtual ~Polymorphic() = default;
};

int* canary_allocate(int n) {
  if (n < 0) throw std::invalid_argument("negative");
  return new int[static_cast<unsigned>(n)];
}

const char* canary_type_name(const Polymorphic& p) { return typeid(p).name(); }
