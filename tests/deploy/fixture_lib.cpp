int naoloop_deploy_fixture() { return 0; }
