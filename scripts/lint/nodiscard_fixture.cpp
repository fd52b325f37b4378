// scripts/lint.sh's self-test of the [[nodiscard]] query: exactly the two functions marked
// "missing" below must be reported, so a query that matches nothing cannot pass unnoticed.
struct Point {
  Point() = default;
  [[nodiscard]] int x() const noexcept { return x_; }
  int y() const noexcept { return y_; }  // missing
  void set(int x) noexcept { x_ = x; }
  int x_ = 0;
  int y_ = 0;
};

[[nodiscard]] inline int twice(int v) noexcept { return 2 * v; }
inline int thrice(int v) noexcept { return 3 * v; }  // missing
inline void ignore(int) noexcept {}

template <class T>
struct Box {
  explicit Box(T v) : value(v) {}
  T value;
};
template <class T>
Box(T) -> Box<T>;

[[nodiscard]] inline int with_lambda(int v) noexcept {
  const auto f = [](int a) { return a + 1; };
  return f(v);
}
