#include "io/obj_mesh.h"

#include <glm/geometric.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace glint {
namespace {

constexpr std::size_t kMaxVertices = 4'000'000;  // refuse absurd files rather than exhaust memory

std::string_view nextToken(std::string_view& line) {
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string_view::npos) {
        line = {};
        return {};
    }
    line.remove_prefix(start);
    const std::size_t end = line.find_first_of(" \t\r");
    const std::string_view token = line.substr(0, end);
    line.remove_prefix(end == std::string_view::npos ? line.size() : end);
    return token;
}

bool parseFloat(std::string_view token, float& value) {
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    return error == std::errc{} && end == token.data() + token.size() && std::isfinite(value);
}

// An OBJ index (1-based, or negative counting back from the end) into a list of `count` elements.
bool resolveIndex(std::string_view token, std::size_t count, std::size_t& index) {
    long value = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc{} || end != token.data() + token.size() || value == 0) return false;
    const long resolved = value > 0 ? value - 1 : static_cast<long>(count) + value;
    if (resolved < 0 || static_cast<std::size_t>(resolved) >= count) return false;
    index = static_cast<std::size_t>(resolved);
    return true;
}

}  // namespace

Result<Mesh> parseObj(std::string_view text, const std::string& fileName) {
    std::vector<glm::vec3> positions, normals;
    Mesh mesh;
    std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> corners;  // (position, normal + 1) -> vertex
    bool anyMissingNormal = false;
    int lineNumber = 0;
    std::size_t lineStart = 0;
    auto fail = [&](const std::string& message) {
        return Error{message}.in(fileName + ":" + std::to_string(lineNumber));
    };
    while (lineStart <= text.size()) {
        const std::size_t lineEnd = std::min(text.find('\n', lineStart), text.size());
        std::string_view line = text.substr(lineStart, lineEnd - lineStart);
        lineStart = lineEnd + 1;
        ++lineNumber;
        const std::string_view keyword = nextToken(line);
        if (keyword == "v" || keyword == "vn") {
            glm::vec3 value;
            for (int i = 0; i < 3; ++i) {
                if (!parseFloat(nextToken(line), value[i])) return fail("expected three numbers after '" + std::string(keyword) + "'");
            }
            (keyword == "v" ? positions : normals).push_back(value);
            if (positions.size() > kMaxVertices) return fail("more than 4 million vertices");
        } else if (keyword == "f") {
            std::vector<std::uint32_t> face;
            for (std::string_view corner = nextToken(line); !corner.empty(); corner = nextToken(line)) {
                const std::size_t slash = corner.find('/');
                std::size_t position = 0, normal = 0;
                if (!resolveIndex(corner.substr(0, slash), positions.size(), position)) {
                    return fail("bad vertex index in face corner '" + std::string(corner) + "'");
                }
                bool hasNormal = false;
                if (slash != std::string_view::npos) {
                    const std::size_t secondSlash = corner.find('/', slash + 1);
                    if (secondSlash != std::string_view::npos && secondSlash + 1 < corner.size()) {
                        if (!resolveIndex(corner.substr(secondSlash + 1), normals.size(), normal)) {
                            return fail("bad normal index in face corner '" + std::string(corner) + "'");
                        }
                        hasNormal = true;
                    }
                }
                anyMissingNormal = anyMissingNormal || !hasNormal;
                const auto key = std::make_pair(position, hasNormal ? normal + 1 : 0);
                auto [it, inserted] = corners.emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
                if (inserted) mesh.vertices.push_back({positions[position], hasNormal ? normals[normal] : glm::vec3(0.0f)});
                face.push_back(it->second);
            }
            if (face.size() < 3) return fail("a face needs at least three corners");
            for (std::size_t i = 1; i + 1 < face.size(); ++i) {
                mesh.indices.insert(mesh.indices.end(), {face[0], face[i], face[i + 1]});
            }
        }
    }
    if (mesh.indices.empty()) return Error{fileName + ": no faces"};
    if (anyMissingNormal) {
        // Smooth normals: area-weighted face normals summed at each vertex.
        for (MeshVertex& v : mesh.vertices) v.normal = glm::vec3(0.0f);
        for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
            MeshVertex &a = mesh.vertices[mesh.indices[i]], &b = mesh.vertices[mesh.indices[i + 1]],
                       &c = mesh.vertices[mesh.indices[i + 2]];
            const glm::vec3 faceNormal = glm::cross(b.position - a.position, c.position - a.position);
            a.normal += faceNormal;
            b.normal += faceNormal;
            c.normal += faceNormal;
        }
    }
    mesh.boundsMin = mesh.boundsMax = mesh.vertices.front().position;
    for (MeshVertex& v : mesh.vertices) {
        const float length = glm::length(v.normal);
        v.normal = length > 0.0f ? v.normal / length : glm::vec3(0.0f, 0.0f, 1.0f);
        mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
    }
    return mesh;
}

Result<Mesh> loadObj(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return Error{"cannot read model '" + path + "'"};
    std::ostringstream text;
    text << file.rdbuf();
    return parseObj(text.str(), path);
}

}  // namespace glint
