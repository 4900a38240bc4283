// Uses the installed rotproof::core: builds the orientation table and prints one exact value.
#include <rotproof/table_builder.hpp>
#include <rotproof/version.hpp>

#include <iostream>

int main() {
  const rotproof::orientation_table table = rotproof::build_orientation_table(rotproof::heading_attitude_bank());
  const rotproof::quaternion& q = table.orientations.at(3).q;  // heading -90: a quarter turn about -y
  std::cout << "rotproof " << rotproof::version_string << ": " << table.orientations.size() << " orientations\n"
            << "#4 q = (" << q.w.to_string() << ", " << q.x.to_string() << ", " << q.y.to_string() << ", "
            << q.z.to_string() << ")\n";
  return table.orientations.size() == 24 ? 0 : 1;
}
