#include "core/search/episode_protocol.h"

#include "core/errors.h"

namespace proreff {

template <>
const std::vector<std::string>& protocolNames<StepCount>() {
    static const std::vector<std::string> names{"decision", "edge"};
    return names;
}
template <>
const std::vector<std::string>& protocolNames<ObserveRule>() {
    static const std::vector<std::string> names{"path", "destination"};
    return names;
}
template <>
const std::vector<std::string>& protocolNames<StopTest>() {
    static const std::vector<std::string> names{"patch", "image"};
    return names;
}

template <class E>
E parseProtocol(const std::string& name) {
    const std::vector<std::string>& names = protocolNames<E>();
    std::string list;
    for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return static_cast<E>(i);
        list += (i ? ", " : "") + names[i];
    }
    throw UsageError("'" + name + "' is not one of " + list);
}

template StepCount parseProtocol<StepCount>(const std::string&);
template ObserveRule parseProtocol<ObserveRule>(const std::string&);
template StopTest parseProtocol<StopTest>(const std::string&);

}  // namespace proreff
