// The 64-bit checksum of checkpoint snapshots and of the input file they
// were made from (README, "Checkpoint and resume").
//
// Four independent accumulators over 32-byte blocks (the i-th little-endian
// 8-byte word of a block goes to accumulator i), each round
// a = rotl(a + w * P2, 31) * P1: the multiply-rotate round of xxHash64, written
// here, not its code nor its output. Each round is a bijection of a for a
// given w, and w -> w * P2 is one too (P2 is odd), so a change confined to
// one accumulator's words (any corrupted byte, any run of up to 8) always
// changes that accumulator and, through the bijective final combine, the
// checksum. The tail (< 32 bytes) is padded with zero bytes to a block; the
// length goes into the combine, so trailing zeros still count. Streaming:
// update() may be called with pieces of any size. Several GB/s, so a
// snapshot of a million objects (~0.2 GB) costs well under a second.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace swarmprop::cli {

static_assert(std::endian::native == std::endian::little, "the snapshot format is little-endian");

class checksum64 {
public:
    void update(std::string_view bytes) noexcept {
        m_length += bytes.size();
        if (m_buffered > 0) {
            const std::size_t take = std::min(bytes.size(), block - m_buffered);
            std::memcpy(m_buffer + m_buffered, bytes.data(), take);
            m_buffered += take;
            bytes.remove_prefix(take);
            if (m_buffered < block) return;
            absorb(m_buffer);
            m_buffered = 0;
        }
        while (bytes.size() >= block) {
            absorb(bytes.data());
            bytes.remove_prefix(block);
        }
        std::memcpy(m_buffer, bytes.data(), bytes.size());
        m_buffered = bytes.size();
    }

    std::uint64_t value() const noexcept {
        std::uint64_t a[4] = {m_acc[0], m_acc[1], m_acc[2], m_acc[3]};
        if (m_buffered > 0) {
            char last[block] = {};
            std::memcpy(last, m_buffer, m_buffered);
            absorb_into(a, last);
        }
        std::uint64_t h = m_length * p3;
        for (int i = 0; i < 4; ++i) h = (h ^ std::rotl(a[i], 8 * i + 1)) * p1 + p2;
        h ^= h >> 33;
        h *= p2;
        h ^= h >> 29;
        h *= p3;
        h ^= h >> 32;
        return h;
    }

    static std::uint64_t of(std::string_view bytes) noexcept {
        checksum64 c;
        c.update(bytes);
        return c.value();
    }

private:
    static constexpr std::size_t block = 32;
    static constexpr std::uint64_t p1 = 0x9E3779B185EBCA87ull;
    static constexpr std::uint64_t p2 = 0xC2B2AE3D27D4EB4Full;
    static constexpr std::uint64_t p3 = 0x165667B19E3779F9ull;

    static void absorb_into(std::uint64_t (&a)[4], const char* data) noexcept {
        for (int i = 0; i < 4; ++i) {
            std::uint64_t w;
            std::memcpy(&w, data + 8 * i, 8);
            a[i] = std::rotl(a[i] + w * p2, 31) * p1;
        }
    }
    void absorb(const char* data) noexcept { absorb_into(m_acc, data); }

    std::uint64_t m_acc[4] = {p1 + p2, p2, 0, ~p1 + 1};
    std::uint64_t m_length = 0;
    char m_buffer[block] = {};
    std::size_t m_buffered = 0;
};

}  // namespace swarmprop::cli
