#include "app/cli.h"
#include "base/heap.h"

int main(int argc, char** argv) {
    base::configure_heap();
    return app::run(argc, argv);
}
