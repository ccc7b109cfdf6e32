// What tinyobjloader lets through silently, checked on the OBJ text before it parses it: a vertex
// coordinate that is not a finite number ("nan", "inf", "1e400", "abc": tinyobjloader reads them as
// 0 or inf) and a face index outside the elements defined so far (an index of 10^20 wraps to a valid
// one). Each is a SceneError "FILE:LINE:COL: error: ...". Lines end with \n, \r\n or a lone \r.
#pragma once
#include <filesystem>
#include <string_view>

namespace lobe {

void check_obj_text(std::string_view text, const std::filesystem::path& path);

} // namespace lobe
