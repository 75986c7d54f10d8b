#include "core/symbolic/expr.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <new>
#include <optional>
#include <vector>

#include "core/common/error.hpp"
#include "core/symbolic/interpolation.hpp"
#include "core/symbolic/numeric.hpp"

namespace causeway::symbolic {
namespace {

// What identifies a node; hashed and compared without building a Node.
struct NodeKey {
  Op op;
  double value;
  SymbolId symbol;
  std::span<const Expr> args;
};

std::uint64_t combine(std::uint64_t h, std::uint64_t v) {
  return h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
}

// splitmix64's finalizer: the table masks low bits, so they must be mixed.
std::uint64_t avalanche(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

std::uint64_t hash_of(const NodeKey& k) {
  std::uint64_t h = static_cast<std::uint64_t>(k.op);
  h = combine(h, std::bit_cast<std::uint64_t>(k.value));
  h = combine(h, k.symbol);
  for (const Expr& a : k.args) h = combine(h, reinterpret_cast<std::uintptr_t>(a.node()));
  return avalanche(h);
}

std::uint32_t newest_serial(std::span<const Expr> args) {
  std::uint32_t newest = 0;
  for (const Expr& a : args) newest = std::max(newest, a.node()->serial);
  return newest;
}

bool same_key(const Node* n, const NodeKey& k) {
  if (n->op != k.op || n->symbol != k.symbol || n->arity != k.args.size()) return false;
  // Bitwise so that 0.0 and -0.0 (and NaNs) stay distinct nodes.
  if (std::bit_cast<std::uint64_t>(n->value) != std::bit_cast<std::uint64_t>(k.value)) return false;
  for (std::size_t i = 0; i < k.args.size(); ++i)
    if (!n->args_storage[i].same(k.args[i])) return false;
  return true;
}

// Memory for the two big structures of the kernel, the nodes and the
// intern table: a model of 1e5 cells makes 1e7 nodes, and both are touched at
// random while it is built. Large blocks ask the kernel for huge pages, so
// that a lookup costs a cache miss and not also a page walk, and a fresh
// block a few page faults instead of one per 4 KiB. Never given back.
void* allocate_block(std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHugePage = std::size_t{1} << 21;
  if (bytes >= kHugePage) {
    std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    // Over-allocate by one huge page to align the start.
    void* raw = mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    auto start = reinterpret_cast<std::uintptr_t>(raw);
    std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) munmap(raw, aligned - start);
    std::uintptr_t end = start + rounded + kHugePage;
    if (end > aligned + rounded) munmap(reinterpret_cast<void*>(aligned + rounded), end - (aligned + rounded));
    madvise(reinterpret_cast<void*>(aligned), rounded, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(aligned);  // zero-filled
  }
#endif
  void* memory = std::calloc(1, bytes);
  if (!memory) throw std::bad_alloc();
  return memory;
}

void free_block(void* memory, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHugePage = std::size_t{1} << 21;
  if (bytes >= kHugePage) {
    munmap(memory, (bytes + kHugePage - 1) / kHugePage * kHugePage);
    return;
  }
#endif
  std::free(memory);
}

// Nodes in blocks of fixed size: stable addresses, and node `serial` is at
// blocks[serial / kBlock][serial % kBlock].
class NodeStore {
 public:
  static constexpr std::uint32_t kBlockBits = 16;
  static constexpr std::uint32_t kBlock = 1u << kBlockBits;
  std::uint32_t size() const { return size_; }
  Node& operator[](std::uint32_t serial) const { return blocks_[serial >> kBlockBits][serial & (kBlock - 1)]; }
  // A new node at the end (serial == the old size).
  template <class Make>
  Node& append(Make&& make) {
    if ((size_ & (kBlock - 1)) == 0) blocks_.push_back(static_cast<Node*>(allocate_block(kBlock * sizeof(Node))));
    Node* node = make(&blocks_.back()[size_ & (kBlock - 1)]);
    ++size_;
    return *node;
  }

 private:
  std::vector<Node*> blocks_;
  std::uint32_t size_ = 0;
};

// Where a node is looked for. Hashing scatters the nodes over the table, so
// once it outgrows the cache every lookup is a miss to memory: at 1e5 cells
// (1e7 nodes) interning took 100 ns a node against 4 ns at 1e4. Instead a
// node's home is a bucket chosen by its newest argument (the highest serial):
// expressions are built bottom-up from nodes just made or just visited, so
// the buckets in use sit near each other and stay in the cache, and growing
// the table walks it in order. Leaves (constants, time) and the nodes a full
// home turns away go to the bucket their hash picks, probing on by bucket.
class InternTable {
 public:
  InternTable() { allocate(1 << 14); }

  const Node* find(const NodeKey& key, std::uint64_t hash, const NodeStore& nodes) const {
    const std::uint32_t check = static_cast<std::uint32_t>(hash >> 32);
    const Bucket& home = buckets_[home_of(key.args.size(), newest_serial(key.args), hash)];
    if (const Node* n = search(home, key, check, nodes)) return n;
    if (!home.overflowed) return nullptr;
    for (std::size_t b = hash & mask_;; b = (b + 1) & mask_) {
      const Bucket& bucket = buckets_[b];
      if (const Node* n = search(bucket, key, check, nodes)) return n;
      if (bucket.used < kSlots) return nullptr;  // a later insert would have stopped here
    }
  }
  // `node` is the newest of `nodes`; grows (re-placing every other node) at
  // an average of four nodes a bucket.
  void insert(const Node& node, std::uint64_t hash, const NodeStore& nodes) {
    if (count_ + 1 > kAverage * capacity_) grow(nodes, node.serial);
    place(node, hash);
    ++count_;
  }

 private:
  static constexpr std::uint32_t kSlots = 7;
  static constexpr std::uint32_t kAverage = 4;  // nodes per bucket before growing
  struct Slot {
    std::uint32_t serial;
    std::uint32_t check;  // high half of the hash
  };
  // One cache line.
  struct alignas(64) Bucket {
    std::uint32_t used;        // slots filled, in order
    std::uint32_t overflowed;  // a node whose home this is went elsewhere
    Slot slots[kSlots];
  };
  static_assert(sizeof(Bucket) == 64);

  static const Node* search(const Bucket& bucket, const NodeKey& key, std::uint32_t check,
                            const NodeStore& nodes) {
    for (std::uint32_t i = 0; i < bucket.used; ++i)
      if (bucket.slots[i].check == check) {
        const Node& n = nodes[bucket.slots[i].serial];
        if (same_key(&n, key)) return &n;
      }
    return nullptr;
  }
  // Serials grow with the table: about four homes a bucket, and newer
  // arguments further on. A node's arguments are older than the node, so
  // the newest argument's serial is below the node count.
  std::size_t home_of(std::size_t arity, std::uint32_t newest_arg, std::uint64_t hash) const {
    return arity == 0 ? hash & mask_ : (newest_arg / kAverage) & mask_;
  }
  void allocate(std::size_t capacity) {
    capacity_ = capacity;
    mask_ = capacity - 1;
    buckets_ = static_cast<Bucket*>(allocate_block(capacity * sizeof(Bucket)));
  }
  void place(const Node& node, std::uint64_t hash) {
    const Slot slot{node.serial, static_cast<std::uint32_t>(hash >> 32)};
    Bucket& home = buckets_[home_of(node.arity, node.newest_arg, hash)];
    if (home.used < kSlots) {
      home.slots[home.used++] = slot;
      return;
    }
    home.overflowed = 1;
    std::size_t b = hash & mask_;
    while (buckets_[b].used == kSlots) b = (b + 1) & mask_;
    buckets_[b].slots[buckets_[b].used++] = slot;
  }
  // Re-places the nodes themselves, in creation order: the old table is
  // released first, so the two are never held at once. Symbols are not in
  // the table (Expr::symbol finds them by id).
  void grow(const NodeStore& nodes, std::uint32_t newest) {
    free_block(buckets_, capacity_ * sizeof(Bucket));
    allocate(capacity_ * 2);
    for (std::uint32_t serial = 0; serial < newest; ++serial) {
      const Node& n = nodes[serial];
      if (n.op == Op::Symbol) continue;
      place(n, hash_of(NodeKey{n.op, n.value, n.symbol, n.args()}));
    }
  }
  Bucket* buckets_ = nullptr;
  std::size_t capacity_ = 0, mask_ = 0;  // in buckets
  std::uint32_t count_ = 0;
};

struct Pool {
  NodeStore storage;  // stable addresses; nodes live for the process
  InternTable interned;  // every node but the symbols
  std::vector<std::string> symbol_names;
  // The node of each symbol, by id (null until first asked for): symbols are
  // looked up constantly (Variable::expr()), and an array beats hashing.
  std::vector<const Node*> symbol_nodes;
};

// Never destroyed: nodes live until the process ends, and tearing down
// millions of them at exit would only cost time.
Pool& pool() {
  static Pool* instance = new Pool;
  return *instance;
}

}  // namespace

struct NodeStorage {
  static Node& append(NodeStore& storage) {
    return storage.append([](void* memory) { return new (memory) Node(); });
  }
};

Expr Node::intern(Op op, double value, SymbolId symbol, std::span<const Expr> args) {
  if (op == Op::Symbol) return Expr::symbol(symbol);  // kept by id, not in the table
  auto& p = pool();
  NodeKey key{op, value, symbol, args};
  std::uint64_t hash = hash_of(key);
  if (const Node* existing = p.interned.find(key, hash, p.storage)) return Expr(existing);
  if (args.size() > 3) internal_error("an expression node takes at most three arguments");
  Node& stored = NodeStorage::append(p.storage);
  stored.op = op;
  stored.value = value;
  stored.symbol = symbol;
  stored.serial = p.storage.size() - 1;
  stored.arity = static_cast<std::uint8_t>(args.size());
  stored.newest_arg = newest_serial(args);
  for (std::size_t k = 0; k < args.size(); ++k) stored.args_storage[k] = args[k];
  p.interned.insert(stored, hash, p.storage);
  return Expr(&stored);
}

Expr::Expr() : Expr(constant(0.0)) {}
Expr::Expr(double value) : Expr(constant(value)) {}

Expr Expr::constant(double value) {
  // 0 and 1 are made constantly (derivatives, simplifications): keep them at hand.
  static const Expr zero = Node::intern(Op::Constant, 0.0, 0, {});
  static const Expr one = Node::intern(Op::Constant, 1.0, 0, {});
  if (std::bit_cast<std::uint64_t>(value) == std::bit_cast<std::uint64_t>(0.0)) return zero;
  if (value == 1.0) return one;
  return Node::intern(Op::Constant, value, 0, {});
}
Expr Expr::symbol(SymbolId id) {
  auto& p = pool();
  if (id >= p.symbol_names.size()) internal_error("unknown symbol id");
  if (id >= p.symbol_nodes.size()) p.symbol_nodes.resize(p.symbol_names.size(), nullptr);
  if (!p.symbol_nodes[id]) {
    Node& stored = NodeStorage::append(p.storage);
    stored.op = Op::Symbol;
    stored.symbol = id;
    stored.serial = p.storage.size() - 1;
    p.symbol_nodes[id] = &stored;
  }
  return Expr(p.symbol_nodes[id]);
}
Expr Expr::time() { return Node::intern(Op::Time, 0.0, 0, {}); }





namespace {

// Light algebra applied at creation; returns nullopt when nothing applies.
std::optional<Expr> simplify(Op op, std::span<const Expr> a) {
  auto is = [](const Expr& e, double v) { return e.is_constant(v); };
  switch (op) {
    case Op::Add:
      if (is(a[0], 0)) return a[1];
      if (is(a[1], 0)) return a[0];
      if (a[1].op() == Op::Neg) return a[0] - a[1].arg(0);
      if (a[0].op() == Op::Neg) return a[1] - a[0].arg(0);
      break;
    case Op::Sub:
      if (is(a[1], 0)) return a[0];
      if (is(a[0], 0)) return -a[1];
      if (a[0].same(a[1])) return Expr(0.0);
      if (a[1].op() == Op::Neg) return a[0] + a[1].arg(0);
      break;
    case Op::Mul:
      if (is(a[0], 0) || is(a[1], 0)) return Expr(0.0);
      if (is(a[0], 1)) return a[1];
      if (is(a[1], 1)) return a[0];
      if (is(a[0], -1)) return -a[1];
      if (is(a[1], -1)) return -a[0];
      // Constants to the left, so 2*x and x*2 are one node.
      if (a[1].is_constant() && !a[0].is_constant()) return a[1] * a[0];
      break;
    case Op::Div:
      if (is(a[1], 1)) return a[0];
      if (is(a[0], 0)) return Expr(0.0);
      if (is(a[1], -1)) return -a[0];
      break;
    case Op::Neg:
      if (a[0].op() == Op::Neg) return a[0].arg(0);
      break;
    case Op::Pow:
      if (is(a[1], 1)) return a[0];
      if (is(a[1], 0)) return Expr(1.0);
      break;
    case Op::IfThenElse:
      if (a[0].is_constant()) return a[0].value() != 0.0 ? a[1] : a[2];
      if (a[1].same(a[2])) return a[1];
      break;
    case Op::NoEvent:
      if (a[0].is_constant() || a[0].is_symbol()) return a[0];
      break;
    default:
      break;
  }
  return std::nullopt;
}

}  // namespace

Expr Expr::create(Op op, std::span<const Expr> args) {
  int expected = symbolic::arity(op);
  if (expected >= 0 && static_cast<std::size_t>(expected) != args.size())
    internal_error("wrong number of arguments for an expression node");
  if (op == Op::Constant || op == Op::Symbol || op == Op::Time)
    internal_error("leaves are made with Expr::constant, Expr::symbol, Expr::time");
  if (op == Op::Table1D || op == Op::Table2D)
    internal_error("table nodes are made with table_lookup (interpolation.hpp)");
  if (is_numeric(op) && !args.empty()) {
    bool all_constant = true;
    for (const Expr& e : args) all_constant = all_constant && e.is_constant();
    if (all_constant) {
      double v[3] = {0, 0, 0};
      for (std::size_t k = 0; k < args.size() && k < 3; ++k) v[k] = args[k].value();
      return constant(apply_op(op, v[0], v[1], v[2]));
    }
  }
  if (auto simpler = simplify(op, args)) return *simpler;
  return Node::intern(op, 0.0, 0, args);
}

Expr Expr::with_args(std::span<const Expr> args) const {
  if (op() == Op::Table1D)
    return table_lookup(static_cast<int>(symbol_id()), args[0], args[1], table_order(value()));
  if (op() == Op::Table2D)
    return table_lookup_2d(static_cast<int>(symbol_id()), args[0], args[1], table_order_1(value()),
                           table_order_2(value()));
  return create(op(), args);
}

Expr Expr::create(Op op, std::initializer_list<Expr> args) {
  return create(op, std::span<const Expr>(args.begin(), args.size()));
}

SymbolId new_symbol(std::string name) {
  auto& names = pool().symbol_names;
  names.push_back(std::move(name));
  return static_cast<SymbolId>(names.size() - 1);
}
const std::string& symbol_name(SymbolId id) { return pool().symbol_names.at(id); }
void rename_symbol(SymbolId id, std::string name) { pool().symbol_names.at(id) = std::move(name); }
std::size_t symbol_count() { return pool().symbol_names.size(); }

Expr operator+(const Expr& a, const Expr& b) { return Expr::create(Op::Add, {a, b}); }
Expr operator-(const Expr& a, const Expr& b) { return Expr::create(Op::Sub, {a, b}); }
Expr operator*(const Expr& a, const Expr& b) { return Expr::create(Op::Mul, {a, b}); }
Expr operator/(const Expr& a, const Expr& b) { return Expr::create(Op::Div, {a, b}); }
Expr operator-(const Expr& a) { return Expr::create(Op::Neg, {a}); }
Expr pow(const Expr& a, const Expr& b) { return Expr::create(Op::Pow, {a, b}); }
Expr sin(const Expr& a) { return Expr::create(Op::Sin, {a}); }
Expr cos(const Expr& a) { return Expr::create(Op::Cos, {a}); }
Expr tan(const Expr& a) { return Expr::create(Op::Tan, {a}); }
Expr asin(const Expr& a) { return Expr::create(Op::Asin, {a}); }
Expr acos(const Expr& a) { return Expr::create(Op::Acos, {a}); }
Expr atan(const Expr& a) { return Expr::create(Op::Atan, {a}); }
Expr sinh(const Expr& a) { return Expr::create(Op::Sinh, {a}); }
Expr cosh(const Expr& a) { return Expr::create(Op::Cosh, {a}); }
Expr tanh(const Expr& a) { return Expr::create(Op::Tanh, {a}); }
Expr exp(const Expr& a) { return Expr::create(Op::Exp, {a}); }
Expr log(const Expr& a) { return Expr::create(Op::Log, {a}); }
Expr log10(const Expr& a) { return Expr::create(Op::Log10, {a}); }
Expr sqrt(const Expr& a) { return Expr::create(Op::Sqrt, {a}); }
Expr abs(const Expr& a) { return Expr::create(Op::Abs, {a}); }
Expr sign(const Expr& a) { return Expr::create(Op::Sign, {a}); }
Expr atan2(const Expr& y, const Expr& x) { return Expr::create(Op::Atan2, {y, x}); }
Expr min(const Expr& a, const Expr& b) { return Expr::create(Op::Min, {a, b}); }
Expr max(const Expr& a, const Expr& b) { return Expr::create(Op::Max, {a, b}); }
Expr der(const Expr& a) { return Expr::create(Op::Der, {a}); }
Expr pre(const Expr& a) { return Expr::create(Op::Pre, {a}); }
Expr no_event(const Expr& a) { return Expr::create(Op::NoEvent, {a}); }
Expr delay(const Expr& e, const Expr& T) { return Expr::create(Op::Delay, {e, T}); }
Expr if_then_else(const Expr& c, const Expr& t, const Expr& e) {
  return Expr::create(Op::IfThenElse, {c, t, e});
}
Expr less(const Expr& a, const Expr& b) { return Expr::create(Op::Lt, {a, b}); }
Expr less_equal(const Expr& a, const Expr& b) { return Expr::create(Op::Le, {a, b}); }
Expr greater(const Expr& a, const Expr& b) { return Expr::create(Op::Gt, {a, b}); }
Expr greater_equal(const Expr& a, const Expr& b) { return Expr::create(Op::Ge, {a, b}); }

}  // namespace causeway::symbolic
