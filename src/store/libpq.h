// libpq, PostgreSQL's client library, loaded when the first PostgreSQL database is opened. Linked
// in, it and the libraries it needs (TLS, Kerberos, LDAP: some twenty) are loaded and relocated at
// the start of every command, a few milliseconds each time, for the few commands given
// `--db postgresql://...`. The functions keep libpq's names and types: `libpq().PQexec(...)`.
#pragma once

#include <libpq-fe.h>

namespace foonkb::pg {

// Every libpq function the store calls.
#define FOONKB_LIBPQ_FUNCTIONS(X)                                                                              \
  X(PQconnectdb) X(PQstatus) X(PQerrorMessage) X(PQsetNoticeProcessor) X(PQfinish) X(PQexec) X(PQprepare)      \
  X(PQexecPrepared) X(PQsendQueryPrepared) X(PQgetResult) X(PQresultStatus) X(PQresultErrorField)              \
  X(PQresultErrorMessage) X(PQcmdStatus) X(PQntuples) X(PQgetvalue) X(PQgetlength) X(PQgetisnull) X(PQclear)   \
  X(PQpipelineStatus) X(PQenterPipelineMode) X(PQexitPipelineMode) X(PQpipelineSync)

struct Libpq {
#define FOONKB_LIBPQ_POINTER(name) decltype(&::name) name = nullptr;
  FOONKB_LIBPQ_FUNCTIONS(FOONKB_LIBPQ_POINTER)
#undef FOONKB_LIBPQ_POINTER
};

// The library's functions, loaded on the first call (and kept for the process); Error(Failed)
// naming the library when it or one of the functions cannot be found.
const Libpq& libpq();

}  // namespace foonkb::pg
