// Bearer-token authorisation: the constant-time comparison, the token file's checks, and every
// method of every Seaway service refusing a call without (or with a wrong) token, on a real
// in-process gRPC server; the health service stays open.
#include "server/call_auth.h"

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include "seaway/v1/hull_service.pb.h"
#include "seaway/v1/hydrodynamics_service.pb.h"
#include "seaway/v1/run_service.pb.h"
#include "server/hull_service.h"
#include "server/hydrodynamics_service.h"
#include "server/run_service.h"
#include "tests/support/temp_dir.h"

namespace seaway::server {
namespace {

TEST(CallAuthTest, ConstantTimeEquals) {
  EXPECT_TRUE(ConstantTimeEquals("abcdefghijklmnop", "abcdefghijklmnop"));
  EXPECT_FALSE(ConstantTimeEquals("abcdefghijklmnoX", "abcdefghijklmnop"));
  EXPECT_FALSE(ConstantTimeEquals("Xbcdefghijklmnop", "abcdefghijklmnop"));
  EXPECT_FALSE(ConstantTimeEquals("abcdefghijklmno", "abcdefghijklmnop"));    // a prefix
  EXPECT_FALSE(ConstantTimeEquals("abcdefghijklmnopq", "abcdefghijklmnop"));  // an extension
  EXPECT_FALSE(ConstantTimeEquals("", "abcdefghijklmnop"));
  EXPECT_FALSE(ConstantTimeEquals(std::string("abcdefghijklmnop\0", 17), "abcdefghijklmnop"));
}

TEST(CallAuthTest, TokenFileChecks) {
  test_support::TempDir dir("seaway-auth");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.File(name)) << text;
    return dir.File(name);
  };
  absl::StatusOr<std::string> ok = ReadTokenFile(write("ok", "  0123456789abcdefXYZ\n"));
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(*ok, "0123456789abcdefXYZ");
  const absl::Status short_token = ReadTokenFile(write("short", "abc\n")).status();
  EXPECT_EQ(short_token.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(short_token.message().find("at least 16"), std::string::npos) << short_token;
  const absl::Status spaced = ReadTokenFile(write("spaced", "0123456789 abcdefgh")).status();
  EXPECT_NE(spaced.message().find("no spaces"), std::string::npos) << spaced;
  const absl::Status missing = ReadTokenFile(dir.File("absent")).status();
  EXPECT_NE(missing.message().find("cannot be read"), std::string::npos) << missing;
}

// Every method of the three services, by name from their descriptors, so a method added later
// is covered without touching this test.
std::vector<std::string> AllSeawayMethods() {
  // The services' .proto files hold no message the server links in, so their descriptors are
  // registered only when their generated objects are linked: take their tables' addresses.
  // (Volatile stores, so the compiler cannot drop the references.)
  const void* volatile linked = &descriptor_table_seaway_2fv1_2fhull_5fservice_2eproto;
  linked = &descriptor_table_seaway_2fv1_2fhydrodynamics_5fservice_2eproto;
  linked = &descriptor_table_seaway_2fv1_2frun_5fservice_2eproto;
  (void)linked;
  std::vector<std::string> methods;
  const google::protobuf::DescriptorPool* pool = google::protobuf::DescriptorPool::generated_pool();
  for (const char* name : {"seaway.v1.HullService", "seaway.v1.HydrodynamicsService", "seaway.v1.RunService"}) {
    const google::protobuf::ServiceDescriptor* s = pool->FindServiceByName(name);
    EXPECT_NE(s, nullptr) << name;
    if (s == nullptr) continue;
    for (int i = 0; i < s->method_count(); ++i) {
      methods.push_back("/" + s->full_name() + "/" + s->method(i)->name());
    }
  }
  return methods;
}

grpc::Status CallWithEmptyRequest(const std::shared_ptr<grpc::Channel>& channel, const std::string& method,
                                  const std::string& authorization) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  if (!authorization.empty()) context.AddMetadata("authorization", authorization);
  grpc::Slice empty("");  // the serialised empty message
  grpc::ByteBuffer request(&empty, 1), response;
  std::promise<grpc::Status> done;
  stub.UnaryCall(&context, method, grpc::StubOptions(), &request, &response,
                 [&done](grpc::Status s) { done.set_value(std::move(s)); });
  return done.get_future().get();
}

TEST(CallAuthTest, EveryMethodRefusesACallWithoutTheToken) {
  // The services' dependencies are never reached: the check comes first in every handler.
  const CallAuthorizer auth("0123456789abcdef-secret");
  HullServiceImpl hulls(nullptr, &auth);
  HydrodynamicsServiceImpl hydrodynamics(nullptr, nullptr, nullptr, nullptr, &auth);
  RunServiceImpl runs(nullptr, nullptr, nullptr, &auth);
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&hulls);
  builder.RegisterService(&hydrodynamics);
  builder.RegisterService(&runs);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  ASSERT_NE(server, nullptr);
  auto channel = grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials());
  const std::vector<std::string> methods = AllSeawayMethods();
  ASSERT_GE(methods.size(), 12u);
  for (const std::string& m : methods) {
    for (const std::string& header : {std::string(), std::string("Bearer wrong-token-0123456789"),
                                      std::string("Bearer 0123456789abcdef-secreT"),
                                      std::string("0123456789abcdef-secret"),  // no scheme
                                      std::string("Bearer 0123456789abcdef-secret-and-more")}) {
      const grpc::Status s = CallWithEmptyRequest(channel, m, header);
      EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << m << " with '" << header << "'";
      EXPECT_EQ(s.error_message().find("secret"), std::string::npos) << "the error echoes the token";
    }
  }
  // Health stays open (probes and load balancers send no token).
  const grpc::Status health = CallWithEmptyRequest(channel, "/grpc.health.v1.Health/Check", "");
  EXPECT_TRUE(health.ok()) << health.error_message();
  server->Shutdown();
}

}  // namespace
}  // namespace seaway::server
