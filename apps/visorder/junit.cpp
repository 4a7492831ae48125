#include "junit.h"

#include "core/file_io.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace vo::cli {

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t')
                out += ' ';
            else
                out += c;
        }
    }
    return out;
}

void write_junit(const std::string& path, const std::string& suite,
                 const std::vector<JunitCase>& cases) {
    int failures = 0, skipped = 0;
    double total = 0;
    for (const auto& c : cases) failures += c.failed, skipped += c.skipped, total += c.seconds;
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x << "<testsuites tests=\"" << cases.size() << "\" failures=\"" << failures << "\" time=\""
      << total << "\">\n";
    x << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << cases.size()
      << "\" failures=\"" << failures << "\" skipped=\"" << skipped << "\" time=\"" << total
      << "\">\n";
    for (const auto& c : cases) {
        x << "    <testcase classname=\"" << xml_escape(c.classname) << "\" name=\""
          << xml_escape(c.name) << "\" time=\"" << c.seconds << "\"";
        if (!c.failed && !c.skipped) {
            x << "/>\n";
            continue;
        }
        x << ">\n";
        if (c.skipped)
            x << "      <skipped message=\"" << xml_escape(c.message) << "\"/>\n";
        else
            x << "      <failure message=\"" << xml_escape(c.message) << "\">"
              << xml_escape(c.details) << "</failure>\n";
        x << "    </testcase>\n";
    }
    x << "  </testsuite>\n</testsuites>\n";
    write_file_atomically(path, x.str());
}

} // namespace vo::cli
