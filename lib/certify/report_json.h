#pragma once
#include "certify/certificate.h"
#include "core/json_io.h"

namespace gs::certify {

// The body of a gs-certificate/1 document (schemas/certificate.schema.json).
Json certificate_body(const CertificateReport& report, const GeoTransform& geo);

}  // namespace gs::certify
