"""The Cyclone DDS configuration fragment that gives one process its DDS Security
identity and permissions, from a folder made by launch/security/make-pki."""
import os


def cyclone_security(pki, name):
    def f(x):
        return "file:" + os.path.join(pki, x)
    return ('<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><Security>'
            '<Authentication><Library path="dds_security_auth" initFunction="init_authentication" '
            'finalizeFunction="finalize_authentication"/>'
            f'<IdentityCA>{f("ca_cert.pem")}</IdentityCA><IdentityCertificate>{f(name + "_cert.pem")}'
            f'</IdentityCertificate><PrivateKey>{f(name + "_key.pem")}</PrivateKey></Authentication>'
            '<AccessControl><Library path="dds_security_ac" initFunction="init_access_control" '
            'finalizeFunction="finalize_access_control"/>'
            f'<PermissionsCA>{f("ca_cert.pem")}</PermissionsCA><Governance>{f("governance.p7s")}</Governance>'
            f'<Permissions>{f(name + "_permissions.p7s")}</Permissions></AccessControl>'
            '<Cryptographic><Library path="dds_security_crypto" initFunction="init_crypto" '
            'finalizeFunction="finalize_crypto"/></Cryptographic>'
            '</Security></Domain></CycloneDDS>\n')


def write_fragment(pki, name):
    """Writes PKI/<name>_cyclone.xml and returns its path."""
    path = os.path.join(pki, f"{name}_cyclone.xml")
    with open(path, "w") as out:
        out.write(cyclone_security(pki, name))
    return path
