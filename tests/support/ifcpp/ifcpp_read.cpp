// Reads an IFC file with IFC++'s ReaderSTEP (Debian's libifcplusplus, a second opinion beside
// web-ifc: it checks every entity's parameter count and every reference against its IFC4 classes)
// and prints one JSON object: {"errors": N, "warnings": N, "entities": N, "counts": {class: n},
// "messages": [first 50]}. Exit 0 when it read the file (whatever it found), 2 on bad usage.
// Usage: ifcpp_read FILE.ifc
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/reader/ReaderSTEP.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

// IFC++ keeps entities alive in reference cycles; a leak report would only be noise here.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

struct Messages {
  int errors = 0, warnings = 0;
  std::vector<std::string> texts;

  static void receive(void* self, shared_ptr<StatusCallback::Message> m) {
    auto* messages = static_cast<Messages*>(self);
    const bool is_error = m->m_message_type == StatusCallback::MESSAGE_TYPE_ERROR;
    const bool is_warning = m->m_message_type == StatusCallback::MESSAGE_TYPE_WARNING ||
                            m->m_message_type == StatusCallback::MESSAGE_TYPE_MINOR_WARNING;
    if (!is_error && !is_warning) return;
    ++(is_error ? messages->errors : messages->warnings);
    // The messages are ASCII (entity names, ids, counts): narrowing keeps them readable.
    std::string text;
    for (wchar_t c : m->m_message_text)
      text += (c >= 0x20 && c < 0x7F && c != '"' && c != '\\') ? char(c) : ' ';
    if (messages->texts.size() < 50) messages->texts.push_back(text);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ifcpp_read FILE.ifc\n";
    return 2;
  }
  auto model = std::make_shared<BuildingModel>();
  ReaderSTEP reader;
  Messages messages;
  reader.setMessageCallBack(&messages, &Messages::receive);
  model->setMessageCallBack(&messages, &Messages::receive);
  const std::string path = argv[1];
  reader.loadModelFromFile(std::wstring(path.begin(), path.end()), model);  // test paths are ASCII
  std::map<std::string, int> counts;
  for (const auto& entry : model->getMapIfcEntities()) ++counts[entry.second->className()];
  std::cout << "{\"errors\":" << messages.errors << ",\"warnings\":" << messages.warnings
            << ",\"entities\":" << model->getMapIfcEntities().size() << ",\"counts\":{";
  bool first = true;
  for (const auto& [name, n] : counts) {
    std::cout << (first ? "" : ",") << '"' << name << "\":" << n;
    first = false;
  }
  std::cout << "},\"messages\":[";
  for (std::size_t i = 0; i < messages.texts.size(); ++i)
    std::cout << (i ? "," : "") << '"' << messages.texts[i] << '"';
  std::cout << "]}\n";
  return 0;
}
