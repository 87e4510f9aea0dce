// A whole file mapped read-only into memory: its bytes without a copy. Binary readers
// (.glb) parse from the mapping, so a big file's buffers are copied once at most (by the
// parser into its own storage), never read into a temporary first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace marionette {

class MappedFile {
public:
    // Throws InputError(path, 0, why) when the file cannot be opened or mapped, or is a directory.
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::span<const std::uint8_t> bytes() const { return {data_, size_}; }

private:
    const std::uint8_t* data_ = nullptr;
    std::size_t size_ = 0;
    void* mapping_ = nullptr;
};

}  // namespace marionette
