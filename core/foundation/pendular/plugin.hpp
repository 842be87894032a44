#pragma once
// The base of every plugin interface. Each interface names its kind
// (`static constexpr const char* kind`), the YAML word under which users choose it.
namespace pendular {

class Plugin {
 public:
  virtual ~Plugin() = default;
};

}  // namespace pendular
